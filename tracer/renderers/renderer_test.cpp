// The integrator interface: each integrator's table of what it supports and one render of each
// through the interface on the default device (lavapipe in CI), tiny, against the integrator used
// directly.
#include <gtest/gtest.h>

#include <stdexcept>

#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/renderers/renderer_factory.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"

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

TEST(RendererSupport, EachRenderersTable) {
    const RendererSupport m = SupportOf(RendererKind::Megakernel);
    EXPECT_TRUE(m.kernelChoice && m.geometryPlacement && m.regenerate && m.motionBlur);
    EXPECT_FALSE(m.compaction || m.materialSort);
    const RendererSupport w = SupportOf(RendererKind::Wavefront);
    EXPECT_TRUE(w.compaction && w.materialSort && w.kernelChoice && w.geometryPlacement &&
                w.motionBlur);
    EXPECT_FALSE(w.regenerate);
    EXPECT_TRUE(w.pathSlots);
    EXPECT_FALSE(m.pathSlots);
}

// What the settings ask of a renderer is the options table's check (apps/render_options.cpp,
// tested in render_option_checks_test.cpp); the factory checks only the devices it is given.
TEST(MakeRenderer, TakesMotionAndRefusesTheWrongDeviceCount) {
    vk::Context& ctx = vk::DefaultContext();
    const Scene scene = TwoFrameScene();
    const GpuSceneData moving = BuildGpuScene(scene, 0, MotionBlur::Always);
    ASSERT_TRUE(moving.HasMotion());
    EXPECT_NO_THROW(
        MakeRenderer({.kind = RendererKind::Wavefront}, {&ctx}, moving));  // it blurs too
    const GpuSceneData still = BuildGpuScene(scene, 0);
    EXPECT_THROW(MakeRenderer({.kind = RendererKind::Wavefront}, {&ctx, &ctx}, still),
                 std::invalid_argument);
    EXPECT_THROW(MakeRenderer({}, {}, still), std::invalid_argument);
}

// Through the interface, the film is bit for bit what the renderer renders on its own, and so
// is the device scheduler's over either renderer (one device, one deterministic chunk).
TEST(MakeRenderer, RendersWhatTheRendererRendersDirectly) {
    vk::Context& ctx = vk::DefaultContext();
    const Scene scene = TwoFrameScene();
    const GpuSceneData data = BuildGpuScene(scene, 0);
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, 8, 8);
    const RenderSettings settings{.width = 8, .height = 8, .spp = 4, .seed = 7, .maxDepth = 4};
    for (const auto& [kind, scheduled] :
         std::vector<std::pair<RendererKind, bool>>{{RendererKind::Megakernel, false},
                                                    {RendererKind::Wavefront, false},
                                                    {RendererKind::Megakernel, true},
                                                    {RendererKind::Wavefront, true}}) {
        SCOPED_TRACE(std::string(RendererKindName(kind)) + (scheduled ? ", scheduled" : ""));
        // One deterministic chunk of all 4 samples: the scheduled film is that chunk's.
        const auto integrator = MakeRenderer(
            {.kind = kind, .scheduled = scheduled, .multi = {.deterministic = true, .chunkSpp = 4}},
            {&ctx}, data);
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
        if (kind == RendererKind::Wavefront) {
            WavefrontRenderer tracer(ctx, data);
            direct = tracer.Render(settings, camera, nullptr, nullptr, &directStats);
        } else {
            MegakernelRenderer tracer(ctx, data);
            direct = tracer.Render(settings, camera, nullptr, nullptr, &directStats);
        }
        for (size_t i = 0; i < film.sum.size(); ++i) {
            // Multi-device merges one chunk here (one device): the same samples, the same sums.
            ASSERT_EQ(film.sum[i], direct.sum[i]) << "pixel " << i;
        }
        EXPECT_EQ(stats.rays, directStats.rays);
        const RenderReport report = integrator->Report(settings, camera, stats);
        if (kind == RendererKind::Wavefront) {
            WavefrontRenderer tracer(ctx, data);
            EXPECT_EQ(report.kernel, "wavefront " + tracer.VariantFor(settings, camera).Name());
            ASSERT_FALSE(report.notes.empty());
            // The device's default compaction (scan on GPUs, subgroup on CPU devices).
            const std::string compaction = CompactionName(DefaultCompaction(ctx.Info().type));
            EXPECT_EQ(report.notes[0].rfind("wavefront, " + compaction + " compaction", 0), 0u)
                << report.notes[0];
        } else {
            MegakernelRenderer tracer(ctx, data);
            EXPECT_EQ(report.kernel, tracer.VariantFor(settings, camera).Name());
        }
        EXPECT_EQ(report.devices.size(), scheduled ? 1u : 0u);
    }
}

}  // namespace
}  // namespace aperture
