// Pearson chi-square goodness-of-fit of a sampler against its density, after Mitsuba 3's
// ChiSquareTest (validation-methods.md section 1.1): samples are binned on a regular grid
// over a 2-D parameter domain, expected counts come from the density integrated over each
// cell (composite Simpson on ires x ires nodes), low cells are pooled, and the p-value is
// compared with a Sidak-corrected level. The spherical domain is (phi, cos theta), which is
// equal-area, so a solid-angle density needs no Jacobian there.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

#include "validation/statistics.h"

namespace aperture::validation {

/// (phi in [-pi, pi], cos theta in [-1, 1]) of a direction (need not be unit length).
glm::dvec2 ToSpherical(glm::dvec3 direction);
glm::dvec3 FromSpherical(glm::dvec2 phiCos);

struct Chi2Report {
    ChiSquareResult chi2;
    double pdfIntegral = 0.0;  // integral of the density over the domain
    double samples = 0.0;      // total samples drawn (accepted or not)
    double binned = 0.0;       // samples that landed in the histogram
    size_t outOfDomain = 0;
    size_t nonFinite = 0;
    std::string Describe() const;
    /// Mitsuba's rule: p >= alpha, plus the sanity checks (no sample outside the domain or in
    /// a zero-density cell, finite values, integral <= 1.1, dof >= 1).
    bool Passed(double alpha) const;
};

class Chi2Grid {
public:
    Chi2Grid(glm::dvec2 lo, glm::dvec2 hi, int resX, int resY, int ires = 5);
    /// 101 x 50 cells over (phi, cos theta): an edge sits at the equator, where the
    /// hemispherical densities here are discontinuous, so no cell straddles the jump.
    static Chi2Grid Spherical(int phiRes = 101, int cosRes = 50, int ires = 5);

    /// Points of the parameter domain where the density must be evaluated, cell by cell.
    const std::vector<glm::dvec2>& Nodes() const { return nodes_; }

    /// Bins one sample (in parameter coordinates). Out-of-domain and non-finite samples are
    /// counted and fail the test.
    void Add(glm::dvec2 p, double weight = 1.0);
    /// Bins a direction in the spherical domain.
    void AddDirection(glm::dvec3 d) { Add(ToSpherical(d)); }

    /// densityAtNodes[k] is the density at Nodes()[k] (per unit parameter area); sampleCount
    /// is every sample drawn, including rejected ones (they carry no weight).
    Chi2Report Test(std::span<const double> densityAtNodes, double sampleCount) const;

    int Cells() const { return resX_ * resY_; }
    const std::vector<double>& Histogram() const { return histogram_; }

private:
    glm::dvec2 lo_, hi_;
    int resX_, resY_, ires_;
    std::vector<glm::dvec2> nodes_;
    std::vector<double> weights_;  // Simpson weight times node area, per node
    std::vector<double> histogram_;
    double binned_ = 0.0;
    size_t outOfDomain_ = 0, nonFinite_ = 0;
};

}  // namespace aperture::validation
