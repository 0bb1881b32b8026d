// The integrator interface: each integrator's table of what it supports and one render of each
// through the interface on the default device (lavapipe in CI), tiny, against the integrator used
// directly.
#include <gtest/gtest.h>

#include <stdexcept>

#include "tracer/integrators/integrator_factory.h"
#include "tracer/integrators/megakernel/path_tracer.h"
#include "tracer/integrators/wavefront/wavefront_tracer.h"
#include "tracer/render/test_scenes.h"
#include "tracer/scene/parser.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;

// A light, a diffuse floor and a sphere; two frames, the sphere moving between them.
Scene TwoFrameScene() {
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 5) +
                             MaterialBlock(1, "0.8 0.8 0.8", 0, 0, 0, 0) +
                             CameraBlock(8, 30, "0 0 10", "0 0 -1") +
                             ObjectBlock(0, "cube", 0, "0 4 0", "0 0 0", "3 0.2 3") +
                             ObjectBlock(1, "cube", 1, "0 -3 0", "0 0 0", "10 0.5 10") +
                             ObjectBlock(2, "sphere", 1, "0 0 0", "0 0 0", "2 2 2");
    return ParseSceneText(text, "t.txt", ".");
}

TEST(IntegratorSupport, EachIntegratorsTable) {
    const IntegratorSupport m = SupportOf(IntegratorKind::Megakernel);
    EXPECT_TRUE(m.kernelChoice && m.geometryPlacement && m.regenerate && m.motionBlur);
    EXPECT_FALSE(m.compaction || m.materialSort);
    const IntegratorSupport w = SupportOf(IntegratorKind::Wavefront);
    EXPECT_TRUE(w.compaction && w.materialSort && w.kernelChoice && w.geometryPlacement &&
                w.motionBlur);
    EXPECT_FALSE(w.regenerate);
    const IntegratorSupport d = SupportOf(IntegratorKind::MultiDevice);
    EXPECT_EQ(d.kernelChoice, m.kernelChoice);
    EXPECT_EQ(d.motionBlur, m.motionBlur);
    EXPECT_EQ(d.compaction, m.compaction);
}

// What the settings ask of an integrator is the options table's check (apps/render_options.cpp,
// tested in render_option_checks_test.cpp); the factory checks only the devices it is given.
TEST(MakeIntegrator, TakesMotionAndRefusesTheWrongDeviceCount) {
    vk::Context& ctx = vk::DefaultContext();
    const Scene scene = TwoFrameScene();
    const GpuSceneData moving = BuildGpuScene(scene, 0, MotionBlur::Always);
    ASSERT_TRUE(moving.HasMotion());
    EXPECT_NO_THROW(
        MakeIntegrator({.kind = IntegratorKind::Wavefront}, {&ctx}, moving));  // it blurs too
    const GpuSceneData still = BuildGpuScene(scene, 0);
    EXPECT_THROW(MakeIntegrator({.kind = IntegratorKind::Wavefront}, {&ctx, &ctx}, still),
                 std::invalid_argument);
    EXPECT_THROW(MakeIntegrator({}, {}, still), std::invalid_argument);
}

// Through the interface, the film is bit for bit what the integrator renders on its own.
TEST(MakeIntegrator, RendersWhatTheIntegratorRendersDirectly) {
    vk::Context& ctx = vk::DefaultContext();
    const Scene scene = TwoFrameScene();
    const GpuSceneData data = BuildGpuScene(scene, 0);
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, 8, 8);
    const RenderSettings settings{.width = 8, .height = 8, .spp = 4, .seed = 7, .maxDepth = 4};
    for (IntegratorKind kind :
         {IntegratorKind::Megakernel, IntegratorKind::Wavefront, IntegratorKind::MultiDevice}) {
        SCOPED_TRACE(IntegratorKindName(kind));
        // One deterministic chunk of all 4 samples: the multi-device film is that chunk's.
        const auto integrator = MakeIntegrator(
            {.kind = kind, .multi = {.deterministic = true, .chunkSpp = 4}}, {&ctx}, data);
        EXPECT_EQ(integrator->Kind(), kind);
        RenderStats stats;
        int64_t lastProgress = 0;
        const FilmSums film = integrator->Render(
            settings, camera, [&](int64_t spp, double) { lastProgress = spp; }, nullptr, &stats);
        EXPECT_EQ(film.spp, 4);
        EXPECT_EQ(lastProgress, 4);
        ASSERT_EQ(film.sum.size(), 64u);
        RenderStats directStats;
        FilmSums direct;
        if (kind == IntegratorKind::Wavefront) {
            WavefrontTracer tracer(ctx, data);
            direct = tracer.Render(settings, camera, nullptr, nullptr, &directStats);
        } else {
            PathTracer tracer(ctx, data);
            direct = tracer.Render(settings, camera, nullptr, nullptr, &directStats);
        }
        for (size_t i = 0; i < film.sum.size(); ++i) {
            // Multi-device merges one chunk here (one device): the same samples, the same sums.
            ASSERT_EQ(film.sum[i], direct.sum[i]) << "pixel " << i;
        }
        EXPECT_EQ(stats.rays, directStats.rays);
        const IntegratorReport report = integrator->Report(settings, camera, stats);
        if (kind == IntegratorKind::Wavefront) {
            WavefrontTracer tracer(ctx, data);
            EXPECT_EQ(report.kernel, "wavefront " + tracer.VariantFor(settings, camera).Name());
            ASSERT_FALSE(report.notes.empty());
            EXPECT_EQ(report.notes[0].rfind("wavefront, subgroup compaction", 0), 0u)
                << report.notes[0];
        } else {
            PathTracer tracer(ctx, data);
            EXPECT_EQ(report.kernel, tracer.VariantFor(settings, camera).Name());
        }
        EXPECT_EQ(report.devices.size(), kind == IntegratorKind::MultiDevice ? 1u : 0u);
    }
}

}  // namespace
}  // namespace aperture
