#include "apps/render_setup.h"

#include <algorithm>

#include "apps/flag_checks.h"
#include "tracer/integrators/wavefront/wavefront_tracer.h"
#include "tracer/render/sampler_choice.h"

namespace aperture {

IntegratorConfig IntegratorConfigFor(const RenderOptions& o) {
    IntegratorConfig config{.kind = IntegratorKindFor(o),
                            .multi = {.deterministic = o.deterministic, .chunkSpp = o.chunkSpp}};
    ParseMaterialSort(o.materialSort, &config.materialSort);
    return config;
}

RenderOptions WithSceneDepth(RenderOptions o, const Scene& scene, std::string* note) {
    note->clear();
    if (o.maxDepthGiven || scene.camera.maxDepth <= 0)
        return o;
    // DEPTH counts the bounces of a path, which is what --max-depth counts
    // (docs/scene-editions.md); a value past the shaders' limit is clamped to it.
    const uint32_t depth = std::min<uint32_t>(uint32_t(scene.camera.maxDepth), gpu::kMaxDepthLimit);
    o.maxDepth = depth;
    *note = "max depth " + std::to_string(depth) + " from the scene's DEPTH " +
            std::to_string(scene.camera.maxDepth) + " (--max-depth overrides it)";
    return o;
}

MotionBlur MotionBlurFor(const RenderOptions& o) {
    return o.motionBlur ? MotionBlur::On : MotionBlur::Off;
}

RenderSettings RenderSettingsFor(const RenderOptions& o, const vk::Context& ctx,
                                 const GpuSceneData& scene, int width, int height, int64_t spp) {
    const IntegratorSupport support = SupportOf(IntegratorKindFor(o));
    RenderSettings settings{
        .width = width,
        .height = height,
        .spp = spp,
        .timeLimit = o.timeLimit,
        .seed = o.seed,
        .maxDepth = o.maxDepth,
        .integrator = o.integrator == "direct" ? gpu::kIntegratorDirect : gpu::kIntegratorPath,
        .kernel = ParseKernelChoice(o.kernel),
        .regenerate = ParseRegenerateChoice(o.regenerate),
        .sampler = ParseSampler(o.sampler),
        .lightSampling = ParseLightSampling(o.lightSampling),
        .samplerSamples = spp,  // the strata span the whole render, all devices
    };
    if (o.batchSeconds)
        settings.targetBatchSeconds = *o.batchSeconds;
    if (o.geometry != "auto") {
        settings.geometry = ParseGeometryPlacement(o.geometry);
    } else if (support.geometryPlacement) {
        settings.geometry = AutoPlacement(ctx.Info().type, scene.shapes.size(),
                                          scene.materials.size(), ctx.Limits());
    }
    if (support.compaction) {
        settings.compaction = DefaultCompaction(ctx.Info().type);
        if (o.compaction)
            ParseCompaction(*o.compaction, &settings.compaction);
    }
    settings.wavefrontPaths = o.pathSlots;
    return settings;
}

std::string GeometryFallbackNotice(const RenderOptions& o, const vk::Context& ctx,
                                   const GpuSceneData& scene, const RenderSettings& settings) {
    if (o.geometry == "auto")
        return "";
    // The same test PathTracer::VariantFor makes (on the first device, with --devices).
    const std::string misfit = PlacementMisfit(settings.geometry, scene.shapes.size(),
                                               scene.materials.size(), ctx.Limits());
    if (misfit.empty())
        return "";
    return "--geometry " + o.geometry + ": " + misfit +
           "; reading shapes and materials from storage buffers instead";
}

}  // namespace aperture
