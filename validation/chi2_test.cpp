// The chi-square harness itself, on host samplers with known densities: it must accept a
// correct sampler and reject a wrong density, a stray sample and an out-of-domain sample.
#include "validation/chi2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace aperture::validation {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> Density(const Chi2Grid& grid, double (*pdf)(glm::dvec3)) {
    std::vector<double> d;
    for (const glm::dvec2& p : grid.Nodes())
        d.push_back(pdf(FromSpherical(p)));
    return d;
}

double CosinePdf(glm::dvec3 w) {
    return w.z > 0.0 ? w.z / kPi : 0.0;
}
double UniformHemispherePdf(glm::dvec3 w) {
    return w.z > 0.0 ? 0.5 / kPi : 0.0;
}

Chi2Grid CosineSamples(int n) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Chi2Grid grid = Chi2Grid::Spherical();
    for (int i = 0; i < n; ++i) {
        const double r = std::sqrt(u(rng)), phi = 2.0 * kPi * u(rng);
        grid.AddDirection({r * std::cos(phi), r * std::sin(phi), std::sqrt(1.0 - r * r)});
    }
    return grid;
}

TEST(Chi2Grid, SphericalCoordinatesRoundTrip) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, -0.4, 0.5));
    const glm::dvec3 back = FromSpherical(ToSpherical(d));
    EXPECT_NEAR(glm::length(back - d), 0.0, 1e-12);
}

TEST(Chi2Grid, SimpsonIntegratesADensityToOne) {
    const Chi2Grid grid = Chi2Grid::Spherical();
    const std::vector<double> d = Density(grid, CosinePdf);
    EXPECT_NEAR(grid.Test(d, 1.0).pdfIntegral, 1.0, 1e-6);
}

TEST(Chi2Grid, AcceptsTheRightDensityAndRejectsAWrongOne) {
    const int n = 200000;
    const Chi2Grid grid = CosineSamples(n);
    const Chi2Report good = grid.Test(Density(grid, CosinePdf), n);
    EXPECT_TRUE(good.Passed(0.01)) << good.Describe();
    const Chi2Report bad = grid.Test(Density(grid, UniformHemispherePdf), n);
    EXPECT_FALSE(bad.Passed(0.01)) << bad.Describe();
}

TEST(Chi2Grid, RejectsSamplesWhereTheDensityIsZeroOrOutsideTheDomain) {
    const int n = 100000;
    Chi2Grid grid = CosineSamples(n);
    grid.AddDirection({0.0, 0.3, -1.0});  // below the horizon, where the pdf is 0
    const Chi2Report stray = grid.Test(Density(grid, CosinePdf), n);
    EXPECT_TRUE(stray.chi2.sampleInZeroCell);
    EXPECT_FALSE(stray.Passed(0.01));

    Chi2Grid planar({0.0, 0.0}, {1.0, 1.0}, 10, 10);
    planar.Add({0.5, 1.5});
    planar.Add({NAN, 0.5});
    std::vector<double> flat(planar.Nodes().size(), 1.0);
    const Chi2Report r = planar.Test(flat, 2);
    EXPECT_EQ(r.outOfDomain, 1u);
    EXPECT_EQ(r.nonFinite, 1u);
    EXPECT_FALSE(r.Passed(0.01));
}

}  // namespace
}  // namespace aperture::validation
