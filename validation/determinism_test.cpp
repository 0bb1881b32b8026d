// Determinism and independence of the random streams across seeds (validation-methods.md
// T24): one seed always gives the same bits; different seeds give estimates whose
// differences, scaled by their own standard errors, are N(0, 1) (Kolmogorov-Smirnov) and
// uncorrelated between seed pairs and between neighbouring pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tracer/scene/parser.h"
#include "validation/render_harness.h"
#include "validation/statistics.h"
#include "validation/tier.h"

namespace aperture::validation {
namespace {

constexpr int kRes = 32;

SceneRenderer& Renderer() {
    // Multiple bounces with Russian roulette: every dimension of the stream is exercised.
    static SceneRenderer r(
        LoadScene(std::string(APERTURE_SOURCE_DIR) + "/scenes/validation/inside_sphere_light.txt"));
    return r;
}

// Welch z of pixel i (red channel) between two renders.
double PairZ(const Estimate& a, const Estimate& b, size_t i) {
    const size_t k = 3 * i;
    return (a.mean.rgb[k] - b.mean.rgb[k]) /
           std::sqrt(a.varianceOfMean->rgb[k] + b.varianceOfMean->rgb[k]);
}

double Correlation(const std::vector<double>& x, const std::vector<double>& y) {
    double mx = 0, my = 0, sxy = 0, sxx = 0, syy = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= x.size();
    my /= y.size();
    for (size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    return sxy / std::sqrt(sxx * syy);
}

TEST(Determinism, SameSeedGivesIdenticalBits) {
    const RenderOutput a = Renderer().Render(kRes, 8, 42, 8);
    const RenderOutput b = RenderScene(
        LoadScene(std::string(APERTURE_SOURCE_DIR) + "/scenes/validation/inside_sphere_light.txt"),
        kRes, 8, 42, 8);  // a fresh tracer and buffers
    ASSERT_EQ(a.film.sum.size(), b.film.sum.size());
    EXPECT_EQ(
        std::memcmp(a.film.sum.data(), b.film.sum.data(), a.film.sum.size() * sizeof(glm::vec4)),
        0);
    EXPECT_EQ(std::memcmp(a.film.sumSq.data(), b.film.sumSq.data(),
                          a.film.sum.size() * sizeof(glm::vec4)),
              0);
}

std::vector<double> SeedPairZ(const std::vector<uint32_t>& seedsA,
                              const std::vector<uint32_t>& seedsB, int64_t spp,
                              std::vector<std::vector<double>>* perPair = nullptr) {
    std::vector<double> z;
    for (size_t p = 0; p < seedsA.size(); ++p) {
        const Estimate a = Renderer().Render(kRes, spp, seedsA[p], 8).estimate;
        const Estimate b = Renderer().Render(kRes, spp, seedsB[p], 8).estimate;
        std::vector<double> pair;
        for (size_t i = 0; i < size_t(kRes * kRes); ++i)
            pair.push_back(PairZ(a, b, i));
        z.insert(z.end(), pair.begin(), pair.end());
        if (perPair)
            perPair->push_back(pair);
    }
    return z;
}

TEST(Independence, DifferentSeedsGiveStandardNormalZScores) {
    const int pairs = TierValue(8, 32);
    const int64_t spp = 64;
    std::vector<uint32_t> a, b;
    for (int p = 0; p < pairs; ++p) {
        a.push_back(1000 + 2 * p);
        b.push_back(1001 + 2 * p);  // adjacent seeds: the weakest case for a hash
    }
    std::vector<std::vector<double>> perPair;
    const std::vector<double> z = SeedPairZ(a, b, spp, &perPair);
    const KsResult ks = KolmogorovSmirnov(z, NormalCdf);
    double sumSq = 0.0;
    for (double v : z)
        sumSq += v * v;
    std::printf("%zu z-scores (%d seed pairs, %lld spp): KS D %.4f p %.3f, mean z^2 %.4f\n",
                z.size(), pairs, (long long)spp, ks.statistic, ks.pValue, sumSq / z.size());
    EXPECT_GT(ks.pValue, 0.001);
    // Pairs of disjoint seeds and neighbouring pixels must not be correlated.
    const double bound = 4.0 / std::sqrt(double(kRes * kRes));
    for (size_t p = 1; p < perPair.size(); ++p)
        EXPECT_LT(std::abs(Correlation(perPair[0], perPair[p])), bound) << p;
    std::vector<double> left, right;
    for (const auto& pair : perPair) {
        for (int y = 0; y < kRes; ++y) {
            for (int x = 0; x + 1 < kRes; ++x) {
                left.push_back(pair[y * kRes + x]);
                right.push_back(pair[y * kRes + x + 1]);
            }
        }
    }
    EXPECT_LT(std::abs(Correlation(left, right)), 4.0 / std::sqrt(double(left.size())));
}

TEST(Independence, TheTestRejectsReusedSeeds) {
    // Power check of the test above: a seed that is ignored (or repeated) gives z = 0.
    const std::vector<double> z = SeedPairZ({5, 6}, {5, 6}, 16);
    EXPECT_LT(KolmogorovSmirnov(z, NormalCdf).pValue, 1e-6);
}

}  // namespace
}  // namespace aperture::validation
