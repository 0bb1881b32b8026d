// Renders of the analytic scenes in scenes/validation/ against their exact images
// (validation-methods.md T13, T15, T16): per-pixel Welch test at Sidak-corrected 1% with
// >= 99.75% of pixel-channels passing, each channel's image mean within 4 standard errors
// and within the stated tolerance, and no non-finite samples. A failing comparison writes
// its p-value map and heat map under validation_output/ in the test's working directory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tracer/scene/parser.h"
#include "validation/analytic_scene.h"
#include "validation/render_harness.h"
#include "validation/statistics.h"
#include "validation/tier.h"

namespace aperture::validation {
namespace {

Scene LoadValidationScene(const std::string& name) {
    return LoadScene(std::string(APERTURE_SOURCE_DIR) + "/scenes/validation/" + name);
}

ImageRGB Constant(int res, double value) {
    ImageRGB img = MakeImageRGB(res, res);
    for (float& v : img.rgb)
        v = float(value);
    return img;
}

// tolerance: |image mean - exact mean| per channel, relative to the exact mean.
void ExpectMatches(const std::string& scene, const RenderOutput& r, const ImageRGB& exact,
                   double tolerance) {
    // The scene and the estimator (the test's parameter name, e.g. sobol_area).
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const std::string name = scene + "_" + test.substr(test.find('/') + 1);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u) << name;
    Estimate truth;
    truth.mean = exact;
    const PixelTestResult t = PixelTest(r.estimate, truth);
    std::printf("%s (%lld spp): %s", name.c_str(), (long long)r.film.spp, Describe(t).c_str());
    EXPECT_GE(t.passingFraction, 0.9975) << name;
    for (int c = 0; c < 3; ++c) {
        EXPECT_LT(std::abs(t.meanZ[c]), 4.0) << name << " channel " << c;
        EXPECT_LE(std::abs(t.meanA[c] - t.meanB[c]),
                  tolerance * std::max(1e-3, std::abs(t.meanB[c])))
            << name << " channel " << c << ": mean " << t.meanA[c] << " vs exact " << t.meanB[c];
    }
    if (!t.passed || ::testing::Test::HasFailure()) {
        std::printf("wrote %s\n",
                    WriteComparisonImages("validation_output", name, r.estimate, truth, t).c_str());
    }
}

int64_t Spp(int64_t ci) {
    return TierValue(ci, 16 * ci);
}

// Every scene with every sampler and light sampling, and mixed light sampling (the cones of
// solid-angle and the area sampler, by power) with the independent sampler (render_harness.h:
// the non-independent samplers are tested through independent replicas, as their per-pixel
// variance is no error estimate).
class AnalyticScenes : public ::testing::TestWithParam<Estimator> {};

std::string EstimatorLabel(const ::testing::TestParamInfo<Estimator>& info) {
    std::string name = info.param.Name();
    for (char& c : name)
        c = (c == '/' || c == '-') ? '_' : c;
    return name;
}

INSTANTIATE_TEST_SUITE_P(
    Estimators, AnalyticScenes,
    ::testing::Values(Estimator{gpu::kSamplerIndependent, gpu::kLightSamplingArea},
                      Estimator{gpu::kSamplerStratified, gpu::kLightSamplingArea},
                      Estimator{gpu::kSamplerSobol, gpu::kLightSamplingArea},
                      Estimator{gpu::kSamplerIndependent, gpu::kLightSamplingSolidAngle},
                      Estimator{gpu::kSamplerStratified, gpu::kLightSamplingSolidAngle},
                      Estimator{gpu::kSamplerSobol, gpu::kLightSamplingSolidAngle},
                      Estimator{gpu::kSamplerIndependent, gpu::kLightSamplingMixed}),
    EstimatorLabel);

TEST_P(AnalyticScenes, DiffuseFurnaceIsItsAlbedoAtAnyDepth) {
    const Scene s = LoadValidationScene("furnace_diffuse.txt");
    for (uint32_t depth : {1u, 8u}) {
        ExpectMatches("furnace_diffuse_d" + std::to_string(depth),
                      RenderScene(s, 32, Spp(256), 1, depth, GetParam()), Constant(32, 0.5), 2e-3);
    }
}

TEST_P(AnalyticScenes, MirrorFurnaceIsExactlyOne) {
    const RenderOutput r =
        RenderScene(LoadValidationScene("furnace_mirror.txt"), 32, 16, 1, 2, GetParam());
    ExpectMatches("furnace_mirror", r, Constant(32, 1.0), 1e-6);
}

TEST_P(AnalyticScenes, GlassFurnaceIsOneIncludingTotalInternalReflection) {
    // Replicas of 16 spp are too skewed here for a t test (rare long TIR paths, roulette
    // weights up to 1 / 0.44): 9 of 3072 pixel-channels failed with sobol while the image
    // mean stayed within 1 standard error; 64 spp per replica make the replica means normal.
    const int64_t spp = GetParam().sampler == gpu::kSamplerIndependent ? Spp(256) : Spp(1024);
    const RenderOutput r =
        RenderScene(LoadValidationScene("furnace_glass.txt"), 32, spp, 1, 64, GetParam());
    ExpectMatches("furnace_glass", r, Constant(32, 1.0), 1e-3);
}

TEST_P(AnalyticScenes, MixtureFurnaceIsOne) {
    const RenderOutput r =
        RenderScene(LoadValidationScene("furnace_mixture.txt"), 32, Spp(256), 1, 64, GetParam());
    ExpectMatches("furnace_mixture", r, Constant(32, 1.0), 1e-3);
}

TEST_P(AnalyticScenes, InsideSphereLightMatchesTheTruncatedSeries) {
    // L_d = rho Le s sum_{k<d} (rho (1 - s))^k, s = (r / R)^2 (see the scene file).
    const Scene s = LoadValidationScene("inside_sphere_light.txt");
    const double rho = 0.5, le = 25.0, frac = (1.0 / 5.0) * (1.0 / 5.0);
    for (uint32_t depth : {1u, 8u}) {
        double expected = 0.0, term = rho * le * frac;
        for (uint32_t k = 0; k < depth; ++k, term *= rho * (1.0 - frac))
            expected += term;
        // With cone sampling NEE is almost noise-free here, which leaves Russian roulette's
        // bimodal weights (survive with 1/8, weight 8) as the noise: a pixel with few survivors
        // has a low mean and a low variance, so a t test at 256 spp rejected 3 of 1024 pixels
        // (image mean within 0.7 standard errors); 1024 spp brings the CLT back.
        const int64_t spp =
            GetParam().lightSampling == gpu::kLightSamplingArea ? Spp(256) : Spp(1024);
        ExpectMatches("inside_sphere_light_d" + std::to_string(depth),
                      RenderScene(s, 32, spp, 3, depth, GetParam()), Constant(32, expected), 5e-3);
    }
}

// The plane scenes: camera rays hit the plane y = 0; L = rho E / pi there. 1024 spp keeps
// four standard errors of the image mean (about 0.6%) near the 0.5% tolerance.
struct PlaneLights {
    bool sphere = false, box = false;
};

ImageRGB PlaneImage(const Scene& scene, PlaneLights lights) {
    const double rho = 0.5;
    glm::dmat4 box(1.0);
    for (const Object& o : scene.objects) {
        if (o.type == ShapeType::Cube && scene.materials[o.material].IsEmitter())
            box = glm::dmat4(ObjectToWorld(o.FrameAt(0)));
    }
    return AnalyticImage(scene, 32, [&](glm::dvec3 o, glm::dvec3 d) {
        // Camera rays in these scenes all go down to the plane (the lights are out of view).
        const glm::dvec3 x = o + (-o.y / d.y) * d, n(0, 1, 0);
        double e = 0.0;
        if (lights.sphere)
            e += SphereLightIrradiance(x, n, {0, 2, 0}, 0.5, 10.0);
        if (lights.box)
            e += BoxLightIrradiance(x, n, box, 4.0);
        return glm::dvec3(rho * e / std::numbers::pi);
    });
}

TEST(AnalyticSceneFormulas, ClosedFormIrradianceAgreesWithQuadrature) {
    const Scene scene = LoadValidationScene("plane_cube_light.txt");
    const glm::dmat4 box(ObjectToWorld(scene.objects[1].FrameAt(0)));
    for (const glm::dvec3 x : {glm::dvec3(0, 0, 0), glm::dvec3(1.5, 0, -2), glm::dvec3(-3, 0, 1)}) {
        const glm::dvec3 n(0, 1, 0);
        const double es = SphereLightIrradiance(x, n, {0, 2, 0}, 0.5, 10.0);
        EXPECT_NEAR(SphereLightIrradianceNumeric(x, n, {0, 2, 0}, 0.5, 10.0), es, 1e-4 * es);
        const double eb = BoxLightIrradiance(x, n, box, 4.0);
        EXPECT_GT(eb, 0.0);
        EXPECT_NEAR(BoxLightIrradianceNumeric(x, n, box, 4.0), eb, 1e-4 * eb);
    }
}

TEST_P(AnalyticScenes, PlaneUnderSphereLight) {
    const Scene s = LoadValidationScene("plane_sphere_light.txt");
    ExpectMatches("plane_sphere_light", RenderScene(s, 32, Spp(1024), 5, 2, GetParam()),
                  PlaneImage(s, {.sphere = true}), 5e-3);
}

TEST_P(AnalyticScenes, PlaneUnderBoxLight) {
    const Scene s = LoadValidationScene("plane_cube_light.txt");
    ExpectMatches("plane_cube_light", RenderScene(s, 32, Spp(1024), 6, 2, GetParam()),
                  PlaneImage(s, {.box = true}), 5e-3);
}

TEST_P(AnalyticScenes, PlaneUnderTwoLights) {
    const Scene s = LoadValidationScene("plane_two_lights.txt");
    ExpectMatches("plane_two_lights", RenderScene(s, 32, Spp(1024), 7, 2, GetParam()),
                  PlaneImage(s, {.sphere = true, .box = true}), 5e-3);
}

TEST_P(AnalyticScenes, BranchChoiceFollowsReflAndRefr) {
    // See scenes/validation/branch_choice.txt: red counts mirror events exactly.
    const int64_t spp = Spp(256);
    const RenderOutput r =
        RenderScene(LoadValidationScene("branch_choice.txt"), 16, spp, 9, 1, GetParam());
    const double p = 0.3, n = double(spp);
    double total = 0.0, dispersion = 0.0, blue = 0.0, blueVar = 0.0;
    for (size_t i = 0; i < r.film.sum.size(); ++i) {
        const glm::vec4 sum = r.film.sum[i], sq = r.film.sumSq[i];
        ASSERT_EQ(sum.a, float(spp));
        EXPECT_EQ(sum.r, sq.r) << "a red sample other than 0 or 1";  // 1^2 = 1, 0^2 = 0
        EXPECT_EQ(sum.r, std::floor(sum.r));
        EXPECT_EQ(sum.g, 0.0f);
        total += sum.r;
        dispersion += (sum.r - n * p) * (sum.r - n * p) / (n * p * (1.0 - p));
        blue += r.estimate.mean.rgb[3 * i + 2];
        blueVar += r.estimate.varianceOfMean->rgb[3 * i + 2];
    }
    const double pixels = double(r.film.sum.size()), trials = pixels * n;
    const double z = (total - trials * p) / std::sqrt(trials * p * (1.0 - p));
    const double dispersionP = ChiSquarePValue(dispersion, pixels);  // counts ~ Binomial(spp, p)
    blue /= pixels;
    const double blueZ = (blue - 0.45) / (std::sqrt(blueVar) / pixels);
    std::printf(
        "branch choice: P(mirror) %.5f (z %.2f), per-pixel dispersion p %.3g, diffuse share %.5f "
        "(z %.2f)\n",
        total / trials, z, dispersionP, blue, blueZ);
    EXPECT_LT(std::abs(z), 4.0);  // binomial variance: conservative under stratification
    if (GetParam().sampler == gpu::kSamplerIndependent) {
        EXPECT_GT(dispersionP, 1e-3);        // over-dispersed: counts not independent per sample
        EXPECT_LT(dispersionP, 1.0 - 1e-3);  // under-dispersed: samples not independent draws
    } else {
        // Stratified and QMC samples of a pixel are not independent draws by design: their
        // counts are under-dispersed, so only the upper tail (correlated excess) is tested.
        EXPECT_GT(dispersionP, 1e-3);
    }
    EXPECT_LT(std::abs(blueZ), 4.0);  // blueVar from the replicas' spread
}

TEST(AnalyticSceneFormulas, SlabTransmittanceIsTheSumOfItsPaths) {
    // The closed form against the explicit sum of the paths with k internal round trips,
    // (1 - R)^2 tau (R tau)^(2k), and the normal-incidence Fresnel ((eta - 1) / (eta + 1))^2.
    EXPECT_NEAR(DielectricReflectance(1.0, 2.2), (1.2 / 3.2) * (1.2 / 3.2), 1e-15);
    const glm::dvec3 sigma(0.02, 5.1, 5.7);
    for (double cosI : {1.0, 0.9, 0.3}) {
        double cosT = 0.0;
        const double r = DielectricReflectance(cosI, 2.2, &cosT);
        const glm::dvec3 tau = glm::exp(-sigma * (0.2 / cosT));
        glm::dvec3 sum(0.0), term = (1.0 - r) * (1.0 - r) * tau;
        for (int k = 0; k < 200; ++k, term *= r * r * tau * tau)
            sum += term;
        const glm::dvec3 closed = AbsorbingSlabTransmittance(cosI, 0.2, sigma, 2.2);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(closed[c], sum[c], 1e-12 * sum[c]) << cosI;
    }
}

TEST_P(AnalyticScenes, AbsorbingGlassSlabIsItsClosedForm) {
    // scenes/validation/absorbing_slab.txt: the gem's glass (IOR 2.2, ABSCOEFF .02 5.1 5.7)
    // as a 0.2-unit slab (x < 0) and a 2-unit slab (x > 0) in front of an emitter of
    // radiance 1; the camera sits on x = 0, so a ray's slab is the sign of its x. Depth 8
    // keeps 3 internal round trips; the next term is (R tau)^8 < 2e-7 of the first.
    const Scene s = LoadValidationScene("absorbing_slab.txt");
    const glm::dvec3 sigma(0.02, 5.1, 5.7);
    const ImageRGB exact = AnalyticImage(s, 32, [&](glm::dvec3, glm::dvec3 d) {
        return AbsorbingSlabTransmittance(std::abs(d.z), d.x < 0.0 ? 0.2 : 2.0, sigma, 2.2);
    });
    ExpectMatches("absorbing_slab", RenderScene(s, 32, Spp(1024), 11, 8, GetParam()), exact, 3e-3);
}

}  // namespace
}  // namespace aperture::validation
