// GPU tests of the megakernel on the default Vulkan device (lavapipe in CI). Closed furnace
// scenes have exact answers: inside a uniform emitter of radiance 1, a convex diffuse object
// of albedo a reflects exactly a, a mirror of tint t reflects t and clear glass transmits 1,
// whatever the emitter's shape, so these check sampling, pdfs and MIS weights together.
#include "tracer/renderers/megakernel/megakernel_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/glm.hpp>

#include "tracer/model/gpu_scene.h"
#include "tracer/render/film.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/nan_scene.h"
#include "tracer/testing/render_test_util.h"
#include "tracer/testing/test_scenes.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;
using testing::RenderAndReadBack;
using testing::RenderResult;

RenderResult Render(const std::string& text, int res, int64_t spp, uint32_t maxDepth,
                    uint32_t seed = 1, double batchSeconds = 0.2,
                    uint32_t integrator = gpu::kIntegratorPath) {
    const Scene scene = ParseSceneText(text, "test.txt", ".");
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    const RenderSettings s{.width = res,
                           .height = res,
                           .spp = spp,
                           .seed = seed,
                           .maxDepth = maxDepth,
                           .integrator = integrator,
                           .targetBatchSeconds = batchSeconds};
    return RenderAndReadBack(tracer, scene, s);
}

// Mean over all pixels and channels, and its standard error from the variance layer.
void ImageMean(const FilmSums& film, double* mean, double* standardError) {
    const ImageRGB m = FilmMean(film);
    const ImageRGB v = FilmVarianceOfMean(film);
    double sum = 0.0, var = 0.0;
    for (size_t i = 0; i < m.rgb.size(); ++i) {
        sum += m.rgb[i];
        var += v.rgb[i];
    }
    const double n = double(m.rgb.size());
    *mean = sum / n;
    *standardError = std::sqrt(var) / n;
}

// A unit-radiance enclosure (given as an OBJECT type and scale) around an object of material 1
// that fills the camera's view.
std::string Furnace(const std::string& objectMaterial, const std::string& enclosure,
                    const std::string& enclosureScale, const std::string& rotat = "0 0 0") {
    return MaterialBlock(0, "1 1 1", 0, 0, 0, 1) + objectMaterial +
           CameraBlock(8, 5.0f, "0 0 3", "0 0 -1") +
           ObjectBlock(0, enclosure, 0, "0 0.5 0", rotat, enclosureScale) +
           ObjectBlock(1, "sphere", 1, "0 0 0", "0 0 0", "2 2 2");
}

void ExpectFurnaceValue(const std::string& text, double expected, uint32_t maxDepth, int64_t spp,
                        uint32_t integrator = gpu::kIntegratorPath) {
    const RenderResult r = Render(text, 8, spp, maxDepth, 1, 0.2, integrator);
    double mean, se;
    ImageMean(r.film, &mean, &se);
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
    EXPECT_NEAR(mean, expected, 4.0 * se + 1e-4) << "standard error " << se;
}

TEST(MegakernelRenderer, DiffuseInSphericalFurnaceReflectsItsAlbedo) {
    ExpectFurnaceValue(Furnace(MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0), "sphere", "20 20 20"),
                       0.5, 1, 256);
}

TEST(MegakernelRenderer, DiffuseInEllipsoidalFurnaceReflectsItsAlbedo) {
    // Non-uniform scale: light sampling must use the point-wise area Jacobian.
    ExpectFurnaceValue(
        Furnace(MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0), "sphere", "12 30 20", "20 30 10"), 0.5,
        1, 256);
}

TEST(MegakernelRenderer, DiffuseInCubeFurnaceReflectsItsAlbedo) {
    ExpectFurnaceValue(
        Furnace(MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0), "cube", "10 25 15", "10 20 30"), 0.5,
        1, 256);
}

TEST(MegakernelRenderer, DeepPathsInFurnaceStillReflectTheAlbedo) {
    // Convex object: after one bounce every path sees the emitter, so depth changes nothing.
    ExpectFurnaceValue(Furnace(MaterialBlock(1, "0.8 0.8 0.8", 0, 0, 0, 0), "sphere", "20 20 20"),
                       0.8, 8, 256);
}

TEST(MegakernelRenderer, MirrorInFurnaceReflectsItsTint) {
    ExpectFurnaceValue(
        Furnace(MaterialBlock(1, "0 0 0", 1, 0, 0, 0, 0, "0.7 0.7 0.7"), "sphere", "20 20 20"), 0.7,
        1, 16);
}

TEST(MegakernelRenderer, GlassInFurnaceConservesEnergy) {
    ExpectFurnaceValue(Furnace(MaterialBlock(1, "0 0 0", 0, 1, 1.5f, 0), "sphere", "20 20 20"), 1.0,
                       64, 1024);
}

TEST(MegakernelRenderer, DirectIntegratorSeesEmittersThroughGlass) {
    ExpectFurnaceValue(Furnace(MaterialBlock(1, "0 0 0", 0, 1, 1.5f, 0), "sphere", "20 20 20"), 1.0,
                       64, 1024, gpu::kIntegratorDirect);
}

TEST(MegakernelRenderer, DirectIntegratorEqualsOneBounceOnDiffuseScenes) {
    // Without mirrors or glass, direct lighting is exactly path tracing with one bounce, and
    // strictly less than the full transport of a closed room.
    const std::string room = MaterialBlock(0, "0.7 0.7 0.7", 0, 0, 0, 0) +
                             MaterialBlock(1, "1 1 1", 0, 0, 0, 5) +
                             CameraBlock(8, 40.0f, "0 0 2", "0 0 -1") +
                             ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "8 8 8") +
                             ObjectBlock(1, "cube", 1, "0 2.5 -1", "0 0 0", "1 0.2 1");
    double direct, directSe, oneBounce, oneBounceSe, full, fullSe;
    ImageMean(Render(room, 8, 512, 8, 3, 0.2, gpu::kIntegratorDirect).film, &direct, &directSe);
    ImageMean(Render(room, 8, 512, 1, 4).film, &oneBounce, &oneBounceSe);
    ImageMean(Render(room, 8, 512, 8, 5).film, &full, &fullSe);
    EXPECT_NEAR(direct, oneBounce, 4.0 * std::hypot(directSe, oneBounceSe));
    EXPECT_GT(full, direct + 10.0 * std::hypot(directSe, fullSe));
}

TEST(MegakernelRenderer, PhongLobeInAFurnaceGivesItsClosedForm) {
    // Diffuse kd plus the normalised Phong lobe ks (n+2)/(2 pi) cos^n(alpha) about the mirror
    // direction, inside a unit-radiance furnace at max depth 1: a point seen at angle theta_o
    // reflects kd + ks (n+2)/(2 pi) int cos^n(alpha) cos(theta_i) dw = kd + ks cos(theta_o),
    // exactly where the lobe stays above the horizon (here theta_o < 22 degrees, n = 10: the
    // lobe below it is under cos^10(68 deg) = 5e-5 of its peak, its share of the integral far
    // less, within the 1e-4 allowed). The image mean is kd + ks E[cos theta_o] over the
    // camera's rays, computed here on the CPU from the same camera rays and sphere.
    const std::string text = Furnace(
        MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0, 10.0f, "0.5 0.5 0.5"), "sphere", "20 20 20");
    const Scene scene = ParseSceneText(text, "test.txt", ".");
    const gpu::GpuMaterial m = ResolveMaterial(scene.materials[1]);
    const CameraBasis basis = ComputeCameraBasis(scene.camera, 0, 8, 8);
    double cosSum = 0.0, cosMin = 1.0;
    constexpr int kGrid = 256;  // sub-pixel positions per image axis
    for (int y = 0; y < kGrid; ++y) {
        for (int x = 0; x < kGrid; ++x) {
            const glm::vec2 px(8.0f * (x + 0.5f) / kGrid, 8.0f * (y + 0.5f) / kGrid);
            const Ray ray = GeneratePrimaryRay(basis, px, glm::vec2(0.0f), 8, 8);
            // Unit sphere at the origin (radius 1: SCALE 2 of the radius-0.5 sphere).
            const double b = glm::dot(ray.origin, ray.direction);
            const double c = glm::dot(ray.origin, ray.origin) - 1.0;
            const double t = -b - std::sqrt(b * b - c);
            const glm::dvec3 hit = glm::dvec3(ray.origin) + t * glm::dvec3(ray.direction);
            const double cosO = -glm::dot(glm::normalize(hit), glm::dvec3(ray.direction));
            cosSum += cosO;
            cosMin = std::min(cosMin, cosO);
        }
    }
    const double meanCos = cosSum / double(kGrid * kGrid);
    ASSERT_GT(cosMin, std::cos(22.0 * 3.14159265358979 / 180.0));  // the premise above
    const double expected = m.diffuse.r + m.phong.r * meanCos;
    const RenderResult r = Render(text, 8, 1024, 1);
    double mean, se;
    ImageMean(r.film, &mean, &se);
    EXPECT_NEAR(mean, expected, 4.0 * se + 1e-4) << "kd " << m.diffuse.r << " ks " << m.phong.r;
    // The power of the check: an image 2% off fails it (se is about 1e-3 here).
    EXPECT_GT(std::abs(1.02 * mean - expected), 4.0 * se + 1e-4);
}

TEST(MegakernelRenderer, EmittersShineFromBothSides) {
    // Camera inside an emissive sphere: every pixel sees its inside.
    const std::string inside = MaterialBlock(0, "1 0.5 0.25", 0, 0, 0, 4) +
                               CameraBlock(8, 40.0f, "0 0 0", "0 0 -1") +
                               ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "10 10 10");
    const ImageRGB in = FilmMean(Render(inside, 8, 4, 8).film);
    // Camera outside an emissive cube: the centre pixel sees its outside.
    const std::string outside = MaterialBlock(0, "1 0.5 0.25", 0, 0, 0, 4) +
                                CameraBlock(8, 5.0f, "0 0 10", "0 0 -1") +
                                ObjectBlock(0, "cube", 0, "0 0 0", "0 0 0", "2 2 2");
    const ImageRGB out = FilmMean(Render(outside, 8, 4, 8).film);
    for (const ImageRGB* img : {&in, &out}) {
        const float* p = img->Pixel(4, 4);
        EXPECT_FLOAT_EQ(p[0], 4.0f);
        EXPECT_FLOAT_EQ(p[1], 2.0f);
        EXPECT_FLOAT_EQ(p[2], 1.0f);
    }
}

TEST(MegakernelRenderer, SameSeedIsBitwiseIdenticalWhateverTheBatches) {
    const std::string scene = MaterialBlock(0, "0.7 0.7 0.7", 0, 0, 0, 0) +
                              MaterialBlock(1, "1 1 1", 0, 0, 0, 5) +
                              CameraBlock(16, 30.0f, "0 0 6", "0 0 -1") +
                              ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "3 3 3") +
                              ObjectBlock(1, "cube", 1, "0 4 0", "0 0 0", "2 0.2 2");
    const RenderResult a = Render(scene, 16, 12, 8, 7, 1e-9);  // batches of 1 spp
    const RenderResult b = Render(scene, 16, 12, 8, 7, 1e9);   // batches 1, 2, 4, 5
    const RenderResult c = Render(scene, 16, 12, 8, 8, 1e9);
    EXPECT_EQ(a.stats.batches, 12);
    EXPECT_LT(b.stats.batches, 12);
    ASSERT_EQ(a.film.sum.size(), b.film.sum.size());
    EXPECT_EQ(std::memcmp(a.film.sum.data(), b.film.sum.data(), a.film.sum.size() * 16), 0);
    EXPECT_EQ(std::memcmp(a.film.sumSq.data(), b.film.sumSq.data(), a.film.sum.size() * 16), 0);
    EXPECT_NE(std::memcmp(a.film.sum.data(), c.film.sum.data(), a.film.sum.size() * 16), 0);
}

class NanGuardPerKernel : public ::testing::TestWithParam<KernelChoice> {};

TEST_P(NanGuardPerKernel, NonFiniteSamplesAreCountedAndKeptOutOfTheFilm) {
    // The left wall's emission is NaN (nan_scene.h): every sample of the left half is NaN,
    // every sample of the right half 0.5.
    const Scene scene = testing::SplitWallsScene(8);
    MegakernelRenderer tracer(vk::DefaultContext(), testing::NanLeftWall(scene));
    const RenderSettings s{.width = 8,
                           .height = 8,
                           .spp = 16,
                           .seed = 1,
                           .maxDepth = 1,
                           .targetBatchSeconds = 1e-9,  // several batches
                           .kernel = GetParam()};
    const RenderResult r = RenderAndReadBack(tracer, scene, s);
    EXPECT_EQ(tracer.VariantFor(s, ComputeCameraBasis(scene.camera, 0, 8, 8)).kind, GetParam());
    EXPECT_EQ(r.stats.nonFiniteSamples, 4u * 8u * 16u);
    EXPECT_GT(r.stats.batches, 1);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            const glm::vec4 sum = r.film.sum[y * 8 + x], sumSq = r.film.sumSq[y * 8 + x];
            const bool left = x < 4;
            ASSERT_EQ(sum, left ? glm::vec4(0.0f) : glm::vec4(8.0f, 8.0f, 8.0f, 16.0f))
                << "pixel " << x << ", " << y;  // finite samples only: 16 x 0.5 on the right
            ASSERT_EQ(glm::vec3(sumSq), glm::vec3(left ? 0.0f : 4.0f));
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, NanGuardPerKernel,
                         ::testing::Values(KernelChoice::Generic, KernelChoice::Specialized,
                                           KernelChoice::Baked),
                         [](const auto& info) {
                             return std::string(KernelChoiceName(info.param));
                         });

// --light-sampling mixed changes only how sphere emitters are sampled: the sample scene's
// lights are boxes, so it renders the area sampler's bits (emitters by power, points by area).
TEST(MegakernelRenderer, MixedLightSamplingWithoutSphereEmittersIsTheAreaSampler) {
    const Scene scene = LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    RenderSettings s{.width = 24, .height = 24, .spp = 4, .seed = 3};
    const RenderResult area = RenderAndReadBack(tracer, scene, s);
    s.lightSampling = gpu::kLightSamplingMixed;
    const RenderResult mixed = RenderAndReadBack(tracer, scene, s);
    ASSERT_EQ(area.film.sum.size(), mixed.film.sum.size());
    EXPECT_EQ(std::memcmp(area.film.sum.data(), mixed.film.sum.data(), area.film.sum.size() * 16),
              0);
    EXPECT_EQ(area.stats.rays, mixed.stats.rays);
}

TEST(MegakernelRenderer, TimeLimitEndsTheRenderWithEveryPixelAtTheFilmsCount) {
    // 2^30 spp would take days: the limit ends the render (BatchWithinTimeLimit, batching.h),
    // after whole batches, so every pixel holds every sample of the count the film reports.
    const Scene scene =
        ParseSceneText(Furnace(MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0), "sphere", "20 20 20"),
                       "test.txt", ".");
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    const RenderSettings s{.width = 8,
                           .height = 8,
                           .spp = int64_t(1) << 30,
                           .timeLimit = 0.3,
                           .seed = 1,
                           .maxDepth = 2,
                           .targetBatchSeconds = 0.02};
    int64_t lastProgress = 0;
    RenderStats stats;
    const FilmSums film = tracer.Render(
        s, ComputeCameraBasis(scene.camera, 0, 8, 8),
        [&](int64_t done, double) { lastProgress = std::max(lastProgress, done); }, nullptr,
        &stats);
    EXPECT_GT(film.spp, 0);
    EXPECT_LT(film.spp, s.spp);
    EXPECT_EQ(lastProgress, film.spp);
    EXPECT_LT(stats.seconds, 5.0);  // ended by the limit, not by a runaway batch
    for (const glm::vec4& p : film.sum)
        ASSERT_EQ(p.a, float(film.spp));
}

TEST(MegakernelRenderer, CountsPathsRaysAndDepth) {
    // Closed furnace, max depth 2: every camera ray hits the object; half of them (by MIS and
    // sampling) end at the emitter after one bounce, so all paths are alive at bounce 0 and 1.
    const RenderResult r =
        Render(Furnace(MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0), "sphere", "20 20 20"), 8, 4, 2);
    const std::vector<uint64_t> alive = r.stats.PathsAlivePerBounce();
    ASSERT_GE(alive.size(), 2u);
    EXPECT_EQ(alive[0], 8u * 8u * 4u);
    EXPECT_EQ(alive[1], 8u * 8u * 4u);  // the bounce off the object always hits the enclosure
    EXPECT_EQ(alive.size(), 2u);        // emitters end paths: nothing reaches bounce 2
    // Per sample: the camera ray, the bounce ray, and a shadow ray unless the light sample
    // fell behind the surface (about half of the enclosure is below the horizon).
    const uint64_t samples = 8u * 8u * 4u;
    EXPECT_GT(r.stats.rays, 2 * samples + samples / 4);
    EXPECT_LT(r.stats.rays, 3 * samples);
}

TEST(MegakernelRenderer, PipelineStatisticsAreTheDriversWhereItReportsThem) {
    const Scene scene =
        ParseSceneText(Furnace(MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0), "sphere", "20 20 20"),
                       "test.txt", ".");
    vk::Context& ctx = vk::DefaultContext();
    MegakernelRenderer tracer(ctx, BuildGpuScene(scene, 0));
    const RenderSettings s{.width = 8, .height = 8, .spp = 1, .maxDepth = 2};
    const std::vector<vk::PipelineStatistic> stats =
        tracer.PipelineStatistics(s, ComputeCameraBasis(scene.camera, 0, 8, 8));
    if (!ctx.ReportsPipelineStatistics()) {
        // lavapipe of Mesa 22.3 has no VK_KHR_pipeline_executable_properties.
        EXPECT_TRUE(stats.empty());
        return;
    }
    ASSERT_FALSE(stats.empty());
    bool anyPositive = false;
    for (const vk::PipelineStatistic& stat : stats) {
        std::printf("%s: %s = %g\n", stat.executable.c_str(), stat.name.c_str(), stat.value);
        EXPECT_TRUE(std::isfinite(stat.value)) << stat.name;
        EXPECT_FALSE(stat.name.empty());
        anyPositive |= stat.value > 0.0;
    }
    EXPECT_TRUE(anyPositive);  // a compiled kernel has instructions and registers
}

}  // namespace
}  // namespace aperture

namespace aperture {
namespace {

// The second moment about the image centre of a small emitter's image, in pixels^2, and its
// total (luminance-free: the red channel).
double SecondMomentPx2(const ImageRGB& image) {
    double sum = 0.0, m2 = 0.0;
    const double cx = 0.5 * image.width, cy = 0.5 * image.height;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const double v = image.rgb[3 * (size_t(y) * image.width + x)];
            const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
            sum += v;
            m2 += v * (dx * dx + dy * dy);
        }
    }
    return m2 / sum;
}

class ThinLens : public ::testing::TestWithParam<bool> {};  // true: the wavefront integrator

TEST_P(ThinLens, BlurIsTheAnalyticCircleOfConfusion) {
    // The format's lens (docs/guide/depth-of-field.md): a disk of radius r in the image plane at
    // |VIEW| = v, rays aimed at the focal sphere of radius f = DOF about the eye. A point on the
    // axis at distance z is then seen by the pixels of a uniform disk of radius
    //   R = r |f - z| / (z (f - v))   (in image-plane tan units; solve for the ray through it),
    // so its image's second moment is R^2 / 2 plus the emitter's own disk (a^2 / 2), less the
    // 1/6 px^2 that measuring at pixel centres removes from a smooth image (x = centre + a
    // uniform offset in the pixel). A tiny sphere light at z = f must be sharp (all its light
    // in the four pixels around the image centre: moment 1/2 px^2), at z = f / 2 blurred to R.
    const float f = 10.0f;
    auto render = [&](float z, CameraBasis* basisOut) {
        std::string camera = CameraBlock(64, 5.0f, "0 0 0", "0 0 -1", 16);
        camera.insert(camera.find("UP 0 1 0\n") + 9, "DOF 10\nAPERATURE 290\n");
        const std::string text =
            MaterialBlock(0, "1 1 1", 0, 0, 0, 100.0f) + camera +
            ObjectBlock(0, "sphere", 0, "0 0 " + std::to_string(-z), "0 0 0", "0.04 0.04 0.04");
        const Scene scene = ParseSceneText(text, "test.txt", ".");
        *basisOut = ComputeCameraBasis(scene.camera, 0, 64, 64);
        if (!GetParam())
            return FilmMean(Render(text, 64, 256, 1).film);
        WavefrontRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
        RenderSettings s{.width = 64, .height = 64, .spp = 256, .seed = 1, .maxDepth = 1};
        RenderStats stats;
        return FilmMean(tracer.Render(s, *basisOut, {}, nullptr, &stats));
    };
    CameraBasis b;
    const ImageRGB sharp = render(f, &b);
    ASSERT_GT(b.lensRadius, 0.0f);
    ASSERT_NEAR(b.focusDistance, f, 1e-5f);
    const double pxPerTan = 64.0 / (2.0 * b.tanHalfX);
    auto emitterDisk = [&](float z) { return 0.02 / z * pxPerTan; };  // radius 0.02
    const double a0 = emitterDisk(f);
    EXPECT_NEAR(SecondMomentPx2(sharp), 0.5, a0 * a0 / 2.0 + 0.05) << "in focus";

    const float z = 0.5f * f;
    const ImageRGB blurred = render(z, &b);
    const double expectedR = b.lensRadius * std::abs(f - z) / (z * (f - b.viewLength)) * pxPerTan;
    ASSERT_GT(expectedR, 5.0);  // a blur the 64x64 image resolves
    const double a = emitterDisk(z);
    const double measuredR = std::sqrt(2.0 * (SecondMomentPx2(blurred) - a * a / 2.0 + 1.0 / 6.0));
    std::printf(
        "%s: circle of confusion: measured %.4f px, analytic %.4f px; in focus: moment %.4f px^2\n",
        GetParam() ? "wavefront" : "megakernel", measuredR, expectedR, SecondMomentPx2(sharp));
    EXPECT_NEAR(measuredR, expectedR, 0.02 * expectedR)
        << "circle of confusion, pixels (lens radius " << b.lensRadius << ")";
    // The check's power: the blur of a lens 5% wider (or the focal distance off by 5%) lies
    // outside the 2% band.
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, ThinLens, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Wavefront" : "Megakernel"; });

}  // namespace
}  // namespace aperture
