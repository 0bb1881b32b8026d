#include "validation/chi2.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace aperture::validation {

namespace {
constexpr double kPi = std::numbers::pi;
// Samples this close outside the domain are round-off at its edge (Mitsuba allows 1e-4).
constexpr double kEdgeTolerance = 1e-5;
}  // namespace

glm::dvec2 ToSpherical(glm::dvec3 d) {
    const double len = glm::length(d);
    return {std::atan2(d.y, d.x), std::clamp(d.z / len, -1.0, 1.0)};
}

glm::dvec3 FromSpherical(glm::dvec2 p) {
    const double s = std::sqrt(std::max(0.0, 1.0 - p.y * p.y));
    return {s * std::cos(p.x), s * std::sin(p.x), p.y};
}

Chi2Grid::Chi2Grid(glm::dvec2 lo, glm::dvec2 hi, int resX, int resY, int ires)
    : lo_(lo), hi_(hi), resX_(resX), resY_(resY), ires_(ires | 1) {
    if (resX < 1 || resY < 1 || ires < 3)
        throw std::invalid_argument("Chi2Grid: bad resolution");
    histogram_.assign(size_t(resX) * size_t(resY), 0.0);
    // Composite Simpson: ires_ (odd) nodes per cell edge, weights h/3 (1 4 2 4 ... 4 1).
    const glm::dvec2 cell = (hi - lo) / glm::dvec2(resX, resY);
    std::vector<double> w1(ires_);
    for (int k = 0; k < ires_; ++k)
        w1[k] = (k == 0 || k == ires_ - 1) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const glm::dvec2 h = cell / double(ires_ - 1);
    nodes_.reserve(histogram_.size() * ires_ * ires_);
    for (int cy = 0; cy < resY; ++cy) {
        for (int cx = 0; cx < resX; ++cx) {
            for (int j = 0; j < ires_; ++j) {
                for (int i = 0; i < ires_; ++i) {
                    glm::dvec2 p = lo + cell * glm::dvec2(cx, cy) + h * glm::dvec2(i, j);
                    // Nudge edge nodes inwards so a density with a jump on a cell edge is
                    // evaluated on the side of the cell being integrated.
                    const glm::dvec2 nudge = 1e-7 * (hi - lo);
                    if (i == 0)
                        p.x += nudge.x;
                    if (i == ires_ - 1)
                        p.x -= nudge.x;
                    if (j == 0)
                        p.y += nudge.y;
                    if (j == ires_ - 1)
                        p.y -= nudge.y;
                    nodes_.push_back(p);
                    weights_.push_back(w1[i] * w1[j] * h.x * h.y / 9.0);
                }
            }
        }
    }
}

Chi2Grid Chi2Grid::Spherical(int phiRes, int cosRes, int ires) {
    return Chi2Grid({-kPi, -1.0}, {kPi, 1.0}, phiRes, cosRes, ires);
}

void Chi2Grid::Add(glm::dvec2 p, double weight) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(weight)) {
        ++nonFinite_;
        return;
    }
    const glm::dvec2 span = hi_ - lo_;
    const glm::dvec2 t = (p - lo_) / span;
    if (t.x < -kEdgeTolerance || t.x > 1.0 + kEdgeTolerance || t.y < -kEdgeTolerance ||
        t.y > 1.0 + kEdgeTolerance) {
        ++outOfDomain_;
        return;
    }
    const int x = std::clamp(int(t.x * resX_), 0, resX_ - 1);
    const int y = std::clamp(int(t.y * resY_), 0, resY_ - 1);
    histogram_[size_t(y) * resX_ + x] += weight;
    binned_ += weight;
}

Chi2Report Chi2Grid::Test(std::span<const double> density, double sampleCount) const {
    if (density.size() != nodes_.size())
        throw std::invalid_argument("Chi2Grid::Test: density size");
    Chi2Report r;
    r.samples = sampleCount;
    r.binned = binned_;
    r.outOfDomain = outOfDomain_;
    r.nonFinite = nonFinite_;
    const size_t perCell = size_t(ires_) * ires_;
    std::vector<double> expected(histogram_.size(), 0.0);
    for (size_t c = 0; c < expected.size(); ++c) {
        double sum = 0.0;
        for (size_t k = c * perCell; k < (c + 1) * perCell; ++k) {
            if (!std::isfinite(density[k]) || density[k] < 0.0)
                ++r.nonFinite;
            else
                sum += weights_[k] * density[k];
        }
        r.pdfIntegral += sum;
        expected[c] = sum * sampleCount;
    }
    r.chi2 = PearsonChiSquare(histogram_, expected);
    return r;
}

std::string Chi2Report::Describe() const {
    char buf[320];
    std::snprintf(buf, sizeof(buf),
                  "chi2 %.1f, dof %d, p %.4g; pdf integral %.5f, binned %.0f of %.0f samples, "
                  "%zu out of domain, %zu non-finite%s",
                  chi2.statistic, chi2.dof, chi2.pValue, pdfIntegral, binned, samples, outOfDomain,
                  nonFinite, chi2.sampleInZeroCell ? ", SAMPLE IN A ZERO-DENSITY CELL" : "");
    return buf;
}

bool Chi2Report::Passed(double alpha) const {
    return chi2.Valid() && outOfDomain == 0 && nonFinite == 0 && pdfIntegral <= 1.1 &&
           std::isfinite(chi2.pValue) && chi2.pValue >= alpha;
}

}  // namespace aperture::validation
