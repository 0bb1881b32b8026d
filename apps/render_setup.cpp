#include "apps/render_setup.h"

#include <optional>

#include "apps/scene_input.h"
#include "tracer/kernels/sampler_choice.h"
#include "tracer/render/batching.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"

namespace aperture {

RendererConfig RendererConfigFor(const RenderOptions& o) {
    return {.kind = o.renderer,
            .scheduled = !o.devices.empty(),
            .multi = {.deterministic = o.deterministic, .chunkSpp = o.chunkSpp}};
}

RenderOptions WithSceneDepth(RenderOptions o, const Scene& scene, std::string* note) {
    note->clear();
    const std::optional<SceneDepth> fromScene = SceneDepthDefault(scene);
    if (o.maxDepth || !fromScene)
        return o;
    o.maxDepth = fromScene->depth;
    *note = fromScene->note;
    return o;
}

std::string GeometryRequested(const RenderOptions& o) {
    return o.geometry ? GeometryPlacementName(*o.geometry) : "auto";
}

MotionBlur MotionBlurFor(const RenderOptions& o) {
    return o.motionBlur ? MotionBlur::On : MotionBlur::Off;
}

RenderSettings RenderSettingsFor(const RenderOptions& o, const vk::Context& ctx,
                                 const GpuSceneData& scene, int width, int height, int64_t spp) {
    const RendererSupport support = SupportOf(o.renderer);
    RenderSettings settings{
        .width = width,
        .height = height,
        .spp = spp,
        .timeLimit = o.timeLimit,
        .seed = o.seed,
        .maxDepth = o.maxDepth.value_or(kDefaultMaxDepth),
        .integrator = o.integrator,
        .compaction = o.compaction,
        .materialSort = o.materialSort,
        .wavefrontPaths = o.pathSlots,
        .kernel = o.kernel,
        .regenerate = o.regenerate,
        .sampler = o.sampler,
        .lightSampling = o.lightSampling.value_or(DefaultLightSampling(ctx.Info().type)),
        .samplerSamples = spp,  // the strata span the whole render, all devices
        .adaptive = o.adaptive,
    };
    // The device's batch length for the megakernel on one device. The wavefront keeps the GPUs'
    // 0.2 s (a longer batch outgrows its path slots: 10% slower on lavapipe at 400x400), and so
    // does --devices (the scheduler's chunks are four batches long).
    const bool deviceBatches = o.renderer == RendererKind::Megakernel && o.devices.empty();
    settings.targetBatchSeconds = o.batchSeconds.value_or(DefaultBatchSeconds(
        deviceBatches ? ctx.Info().type : VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU));
    if (o.geometry) {
        settings.geometry = *o.geometry;
    } else if (support.geometryPlacement) {
        settings.geometry = AutoPlacement(ctx.Info().type, scene.shapes.size(),
                                          scene.materials.size(), ctx.Limits());
    }
    return settings;
}

RunInfo RunInfoFor(const RenderOptions& o, const RenderSettings& settings,
                   const RenderReport& report, int frame, const std::string& device,
                   bool interrupted) {
    return {.scene = o.scene,
            .frame = frame,
            .width = settings.width,
            .height = settings.height,
            .seed = o.seed,
            .maxDepth = settings.maxDepth,
            .integrator = ChoiceName(kIntegratorChoices, o.integrator),
            .kernel = report.kernel,
            .geometry = GeometryPlacementName(report.geometry),
            .geometryRequested = GeometryRequested(o),
            .regeneratePaths = report.regeneratePaths,
            .sampler = SamplerName(o.sampler),
            .lightSampling = LightSamplingName(settings.lightSampling),
            .device = device,
            .interrupted = interrupted,
            .devices = report.devices,
            .schedule = report.schedule,
            .chunkSpp = report.chunkSpp};
}

std::string GeometryFallbackNotice(const RenderOptions& o, const vk::Context& ctx,
                                   const GpuSceneData& scene, const RenderSettings& settings) {
    if (!o.geometry)
        return "";
    // The same test MegakernelRenderer::VariantFor makes (on the first device, with --devices).
    const std::string misfit = PlacementMisfit(settings.geometry, scene.shapes.size(),
                                               scene.materials.size(), ctx.Limits());
    if (misfit.empty())
        return "";
    return "--geometry " + std::string(GeometryPlacementName(*o.geometry)) + ": " + misfit +
           "; reading shapes and materials from storage buffers instead";
}

}  // namespace aperture
