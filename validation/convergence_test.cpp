// Convergence order (validation-methods.md T25): MSE against samples per pixel, averaged over
// independent seeds, against a long reference render whose own noise (its variance of the
// mean, Whittle et al. 2017) is subtracted. Independent sampling must give slope -1 +/- 0.05
// on log-log axes, and the last octaves must keep that slope: a flattening curve is bias.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tracer/scene/parser.h"
#include "validation/analytic_scene.h"
#include "validation/render_harness.h"
#include "validation/statistics.h"
#include "validation/tier.h"

namespace aperture::validation {
namespace {

struct Curve {
    std::vector<double> log2Spp, log2Mse;
};

Curve MeasureCurve(const std::string& sceneFile, int res, int levels, int seeds, int64_t refSpp,
                   uint32_t depth) {
    SceneRenderer renderer(
        LoadScene(std::string(APERTURE_SOURCE_DIR) + "/scenes/validation/" + sceneFile));
    const RenderOutput ref = renderer.Render(res, refSpp, 999999, depth);
    double refNoise = 0.0;  // mean variance of the reference's pixel means
    for (float v : ref.estimate.varianceOfMean->rgb)
        refNoise += v;
    refNoise /= double(ref.estimate.varianceOfMean->rgb.size());
    Curve c;
    for (int l = 0; l < levels; ++l) {
        const int64_t spp = int64_t(1) << l;
        double mse = 0.0;
        for (int s = 0; s < seeds; ++s) {
            const Estimate e = renderer.Render(res, spp, uint32_t(7 + s), depth).estimate;
            for (size_t i = 0; i < e.mean.rgb.size(); ++i) {
                const double d = double(e.mean.rgb[i]) - ref.estimate.mean.rgb[i];
                mse += d * d;
            }
        }
        mse = mse / (double(seeds) * double(ref.estimate.mean.rgb.size())) - refNoise;
        c.log2Spp.push_back(double(l));
        c.log2Mse.push_back(std::log2(mse));
        std::printf("  %5lld spp: MSE %.4e\n", (long long)spp, mse);
    }
    return c;
}

void ExpectSlopeMinusOne(const Curve& c, const char* name) {
    const LineFit all = FitLine(c.log2Spp, c.log2Mse);
    const size_t n = c.log2Spp.size(), tail = 4;
    const std::vector<double> tx(c.log2Spp.end() - tail, c.log2Spp.end()),
        ty(c.log2Mse.end() - tail, c.log2Mse.end());
    const LineFit last = FitLine(tx, ty);
    std::printf("%s: slope %.4f over %zu octaves, last %zu levels %.4f\n", name, all.slope, n - 1,
                tail, last.slope);
    EXPECT_NEAR(all.slope, -1.0, 0.05) << name;
    EXPECT_NEAR(last.slope, all.slope, 0.1)
        << name << ": the curve flattens (bias or a noisy reference)";
}

TEST(Convergence, PlaneUnderSphereLightHasSlopeMinusOne) {
    const int levels = TierValue(9, 12), seeds = TierValue(8, 16);
    const Curve c =
        MeasureCurve("plane_sphere_light.txt", 16, levels, seeds, int64_t(64) << (levels - 1), 2);
    ExpectSlopeMinusOne(c, "plane_sphere_light");
}

TEST(Convergence, InsideSphereLightWithRouletteHasSlopeMinusOne) {
    const int levels = TierValue(9, 12), seeds = TierValue(8, 16);
    const Curve c =
        MeasureCurve("inside_sphere_light.txt", 16, levels, seeds, int64_t(64) << (levels - 1), 8);
    ExpectSlopeMinusOne(c, "inside_sphere_light");
}

}  // namespace
}  // namespace aperture::validation
