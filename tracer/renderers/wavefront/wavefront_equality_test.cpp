// The wavefront integrator runs the megakernel's path code (shaders/lib/path_vertex.glsl)
// built the same way (KernelSpecialization: the scene's features, baked scenes, geometry
// placement, motion blur), so on every scene class it must give an image statistically equal
// to the megakernel's at 128x128: the per-pixel Welch test plus image-mean z
// (validation/image_compare.h), independent seeds, each class under another kernel build,
// geometry placement and compaction so that between them every one is exercised.
// On CPU devices (lavapipe) both integrators also run the same machine code per path, so the
// same seed must give the same bits; GPUs may contract arithmetic differently per kernel, so
// there the bitwise check only logs.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "shaders/shared/gpu_types.h"
#include "tracer/render/film.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"
#include "tracer/renderers/wavefront/wf_types.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"
#include "validation/image_compare.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;

constexpr int kRes = 128;

struct Case {
    Scene scene;
    MotionBlur motion = MotionBlur::Off;
    KernelChoice kernel = KernelChoice::Specialized;
    GeometryPlacement geometry = GeometryPlacement::Storage;
    uint32_t compaction = gpu::kCompactionSubgroup;
    int64_t spp = 8;
    uint32_t sampler = gpu::kSamplerIndependent;
    uint32_t lightSampling = gpu::kLightSamplingArea;
};

Scene SceneFile(const std::string& name) {
    return LoadScene(APERTURE_SOURCE_DIR "/scenes/" + name);
}

std::string SceneText(const std::string& name) {
    std::ifstream in(APERTURE_SOURCE_DIR "/scenes/" + name);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

RenderSettings SettingsFor(const Case& c, uint32_t seed) {
    RenderSettings s{.width = kRes, .height = kRes, .spp = c.spp, .seed = seed, .maxDepth = 8};
    s.compaction = c.compaction;
    s.kernel = c.kernel;
    s.geometry = c.geometry;
    s.sampler = c.sampler;
    s.lightSampling = c.lightSampling;
    s.wavefrontPaths = 20000;  // fewer slots than samples: finished paths' slots are refilled
    return s;
}

template <typename Tracer>
FilmSums Render(const Case& c, uint32_t seed, KernelVariant* variant = nullptr) {
    Tracer tracer(vk::DefaultContext(), BuildGpuScene(c.scene, 0, c.motion));
    const RenderSettings s = SettingsFor(c, seed);
    const CameraBasis camera = ComputeCameraBasis(c.scene.camera, 0, s.width, s.height);
    if (variant)
        *variant = tracer.VariantFor(s, camera);
    RenderStats stats;
    FilmSums film = tracer.Render(s, camera, {}, nullptr, &stats);
    EXPECT_EQ(stats.nonFiniteSamples, 0u);
    return film;
}

validation::Estimate ToEstimate(const FilmSums& film) {
    return {FilmMean(film), FilmVarianceOfMean(film), double(film.spp)};
}

bool SameBits(const FilmSums& a, const FilmSums& b) {
    return a.sum.size() == b.sum.size() &&
           std::memcmp(a.sum.data(), b.sum.data(), a.sum.size() * sizeof(glm::vec4)) == 0 &&
           std::memcmp(a.sumSq.data(), b.sumSq.data(), a.sumSq.size() * sizeof(glm::vec4)) == 0;
}

void ExpectMatchesTheMegakernel(const Case& c) {
    KernelVariant wavefrontVariant, megakernelVariant;
    const FilmSums w = Render<WavefrontRenderer>(c, 11, &wavefrontVariant);
    const FilmSums m = Render<MegakernelRenderer>(c, 2024, &megakernelVariant);
    // Both ran the build asked for, after the same fallbacks.
    EXPECT_EQ(wavefrontVariant.kind, megakernelVariant.kind);
    EXPECT_EQ(wavefrontVariant.features, megakernelVariant.features);
    EXPECT_EQ(wavefrontVariant.geometry, c.geometry);
    const validation::PixelTestResult t = validation::PixelTest(ToEstimate(w), ToEstimate(m));
    EXPECT_TRUE(t.passed) << wavefrontVariant.Name() << ", " << GeometryPlacementName(c.geometry)
                          << ", " << CompactionName(c.compaction) << ":\n"
                          << validation::Describe(t);
    // A lit image, not two black ones.
    double total = 0.0;
    for (const glm::vec4& v : w.sum)
        total += v.r + v.g + v.b;
    EXPECT_GT(total / double(w.sum.size() * c.spp), 0.01);

    const FilmSums sameSeed = Render<MegakernelRenderer>(c, 11);
    const bool same = SameBits(w, sameSeed);
    if (vk::DefaultContext().Info().type == VK_PHYSICAL_DEVICE_TYPE_CPU) {
        EXPECT_TRUE(same) << "the same seed gave other bits than the megakernel";
    } else {
        std::printf("same seed as the megakernel: %s bits\n", same ? "the same" : "other");
    }
}

TEST(WavefrontEquality, Diffuse) {
    // The sample scene: Lambertian walls and spheres, one box light; the baked kernel.
    ExpectMatchesTheMegakernel({.scene = SceneFile("sampleScene.txt"),
                                .kernel = KernelChoice::Baked,
                                .geometry = GeometryPlacement::Uniform});
}

TEST(WavefrontEquality, MirrorGlassPhongAndTwoEmitters) {
    // scenes/materials.txt: diffuse, Phong, mirror, clear and absorbing glass, a mixture and
    // two lights, through the shared-memory placement and the scan compaction.
    ExpectMatchesTheMegakernel({.scene = SceneFile("materials.txt"),
                                .geometry = GeometryPlacement::Shared,
                                .compaction = gpu::kCompactionScan});
}

TEST(WavefrontEquality, ThinLens) {
    ExpectMatchesTheMegakernel({.scene = SceneFile("dofScene.txt"),
                                .kernel = KernelChoice::Auto,
                                .compaction = gpu::kCompactionAtomic});
}

TEST(WavefrontEquality, ScatteringAndAbsorbingMedia) {
    // A scattering glass sphere and an absorbing glass cube lit from above; every feature
    // compiled in (the generic kernel), no compaction.
    const std::string text =
        MaterialBlock(0, "1 1 1", 0, 0, 0, 10) + MaterialBlock(1, "0.75 0.75 0.75", 0, 0, 0, 0) +
        "MATERIAL 2\nRGB 0 0 0\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 1\nREFRIOR 1.33\n"
        "SCATTER 1\nABSCOEFF 0.2 0.5 1.0\nRSCTCOEFF 1.5\nEMITTANCE 0\n\n"
        "MATERIAL 3\nRGB 0 0 0\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 1\nREFRIOR 1.5\n"
        "SCATTER 0\nABSCOEFF 1.5 0.3 0.1\nRSCTCOEFF 0\nEMITTANCE 0\n\n" +
        CameraBlock(kRes, 40.0f, "0 4 10", "0 -0.2 -1") +
        ObjectBlock(0, "cube", 0, "0 8 0", "0 0 0", "4 0.2 4") +
        ObjectBlock(1, "cube", 1, "0 0 0", "0 0 0", "14 0.02 14") +
        ObjectBlock(2, "cube", 1, "0 4 -4", "0 0 0", "14 10 0.02") +
        ObjectBlock(3, "sphere", 2, "-1.5 1.6 0", "0 0 0", "3 3 3") +
        ObjectBlock(4, "cube", 3, "1.8 1.2 0.5", "0 30 0", "2 2.4 2");
    ExpectMatchesTheMegakernel({.scene = ParseSceneText(text, "media.txt", "."),
                                .kernel = KernelChoice::Generic,
                                .geometry = GeometryPlacement::Uniform,
                                .compaction = gpu::kCompactionNone,
                                .spp = 16});
}

TEST(WavefrontEquality, Meshes) {
    // scenes/meshes/meshScene.txt: OBJ meshes in a BVH (the triangle kernels).
    ExpectMatchesTheMegakernel(
        {.scene = SceneFile("meshes/meshScene.txt"), .geometry = GeometryPlacement::Shared});
}

TEST(WavefrontEquality, MotionBlur) {
    // The sample scene with a sphere and the camera moving during the shutter.
    std::string text = SceneText("sampleScene.txt");
    const std::string eye =
        "frame 0\nEYE         0 4.5 12\nVIEW        0 0 -1\nUP          0 1 0\n";
    const std::string sphere = "TRANS       2 5 2\nROTAT       0 180 0\nSCALE       2.5 2.5 2.5\n";
    ASSERT_NE(text.find(eye), std::string::npos);
    ASSERT_NE(text.find(sphere), std::string::npos);
    text.replace(text.find(eye), eye.size(),
                 eye + "frame 1\nEYE 0.5 4.5 12\nVIEW 0 0 -1\nUP 0 1 0\n");
    text.replace(text.find(sphere), sphere.size(),
                 sphere + "frame 1\nTRANS 0 6 2\nROTAT 0 180 0\nSCALE 2.5 2.5 2.5\n");
    const Scene scene = ParseSceneText(text, "motion.txt", ".");
    ASSERT_TRUE(BuildGpuScene(scene, 0, MotionBlur::On).HasMotion());
    ExpectMatchesTheMegakernel(
        {.scene = scene, .motion = MotionBlur::On, .geometry = GeometryPlacement::Uniform});
}

TEST(WavefrontEquality, SeveralEmitters) {
    // A Lambertian plane under a sphere light and a box light (next-event estimation picks
    // one by power), generic kernel, atomic compaction.
    ExpectMatchesTheMegakernel({.scene = SceneFile("validation/plane_two_lights.txt"),
                                .kernel = KernelChoice::Generic,
                                .compaction = gpu::kCompactionAtomic});
}

// The sampler's stream travels in the path slots (wf_path_state.glsl) and the light sampling
// is the shared path step's: each gives the megakernel's bits on lavapipe. On GPUs the
// megakernel's MIS reuses NEE's box-face densities, which the wavefront computes again
// (lib/light_face_density.glsl): the Welch test compares the two there.
TEST(WavefrontEquality, SobolSamplerAndSolidAngleLightSampling) {
    ExpectMatchesTheMegakernel({.scene = SceneFile("validation/plane_two_lights.txt"),
                                .sampler = gpu::kSamplerSobol,
                                .lightSampling = gpu::kLightSamplingSolidAngle});
}

TEST(WavefrontEquality, StratifiedSamplerOnMirrorGlassAndPhong) {
    ExpectMatchesTheMegakernel(
        {.scene = SceneFile("materials.txt"), .sampler = gpu::kSamplerStratified});
}

TEST(WavefrontEquality, TheTestSeesATenPercentDimmerLight) {
    // Negative control at the same size and sample count: a megakernel whose light is 10%
    // dimmer must fail the comparison the integrators pass.
    std::string text = SceneText("sampleScene.txt");
    const std::string light = "EMITTANCE   15";
    ASSERT_NE(text.find(light), std::string::npos);
    Case c{.scene = SceneFile("sampleScene.txt")};
    const FilmSums w = Render<WavefrontRenderer>(c, 11);
    text.replace(text.find(light), light.size(), "EMITTANCE   13.5");
    c.scene = ParseSceneText(text, "dimmer.txt", ".");
    const FilmSums m = Render<MegakernelRenderer>(c, 2024);
    EXPECT_FALSE(validation::PixelTest(ToEstimate(w), ToEstimate(m)).passed);
}

}  // namespace
}  // namespace aperture
