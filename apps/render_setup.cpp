#include "apps/render_setup.h"

#include <optional>

#include "apps/flag_checks.h"
#include "apps/scene_input.h"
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
    const std::optional<SceneDepth> fromScene = SceneDepthDefault(scene);
    if (o.maxDepthGiven || !fromScene)
        return o;
    o.maxDepth = fromScene->depth;
    *note = fromScene->note;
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
