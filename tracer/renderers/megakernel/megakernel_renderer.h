// The megakernel renderer: one thread runs a whole path (path_trace.comp), over the film in
// batches until a sample or time budget is spent; it collects the counters the stats file
// reports.
#pragma once

#include <atomic>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tracer/kernels/kernel_features.h"
#include "tracer/kernels/kernel_specialization.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/render/batching.h"
#include "tracer/render/film_sums.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/render_stats.h"
#include "tracer/render/renderer.h"
#include "tracer/render/scene_buffers.h"
#include "tracer/scene/camera.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/compute_pipeline.h"
#include "tracer/vk/context.h"

namespace aperture {

/// What the megakernel honours: every variant choice except the wavefront's queues, and
/// adaptive sampling (adaptive_sampling.h).
RendererSupport MegakernelSupport();

class MegakernelRenderer final : public Renderer {
public:
    MegakernelRenderer(vk::Context& ctx, const GpuSceneData& scene);

    RendererKind Kind() const override { return RendererKind::Megakernel; }
    RendererSupport Support() const override { return MegakernelSupport(); }
    RenderReport Report(const RenderSettings& settings, const CameraBasis& camera,
                        const RenderStats& stats) const override;

    /// The pipeline Render uses for these settings and this camera. Throws std::runtime_error
    /// when settings.kernel is Baked and the scene cannot be baked (CanBake says why).
    KernelVariant VariantFor(const RenderSettings& settings, const CameraBasis& camera) const;

    /// Bakes kernels with `choices` instead of BakeChoicesFor this device: tests and benchmarks
    /// compare another kind of device's choices on this one (the images must not change).
    void SetBakeChoices(const BakeChoices& choices) { bakeChoices_ = choices; }

    /// Why this scene cannot use `placement` on this device (empty: it can).
    std::string GeometryMisfit(GeometryPlacement placement) const;

    /// What the driver reports of the pipeline Render uses for these settings (registers, stack
    /// and shared memory on NVIDIA); empty where the device does not report (vk::ComputePipeline).
    std::vector<vk::PipelineStatistic> PipelineStatistics(const RenderSettings& settings,
                                                          const CameraBasis& camera);

    /// Renders one image. Stops early, after the current batch, when *stop becomes true.
    /// settings.adaptive: a pilot, then the rest of the budget by its counts
    /// (adaptive_sampling.h); the film holds the samples after the pilot only, sum.a counting
    /// them per pixel, and film.spp is the budget spent, pilot included. Throws
    /// std::invalid_argument for adaptive with a time limit or below kMinAdaptiveSpp.
    FilmSums Render(const RenderSettings& settings, const CameraBasis& camera,
                    const ProgressFn& progress, const std::atomic<bool>* stop,
                    RenderStats* stats) override;

private:
    vk::ComputePipeline& PipelineFor(const KernelVariant& variant, bool adaptive);
    // Binds the scene, the film and the per-pixel sample ends (kBindingSampleEnd).
    void Bind(vk::ComputePipeline& pipeline, const vk::Buffer& sum, const vk::Buffer& sumSq,
              const vk::Buffer& counters, const vk::Buffer& sampleEnd) const;

    vk::Context& ctx_;
    glm::dvec3 origin_;  // GpuSceneData::origin: cameras are shifted by it
    KernelSpecialization kernels_;
    uint32_t shapeCount_;
    uint32_t materialCount_;
    uint32_t emitterCount_;
    SceneBuffers buffers_;
    std::span<const uint32_t> kernel_;
    // What the kernel's sample-end binding reads without --adaptive: nothing, but the binding
    // is declared in every build, so something must be bound.
    vk::Buffer noSampleEnd_;
    // Built on first use: a render with and one without a lens (or --adaptive) need different
    // pipelines.
    struct CachedPipeline {
        KernelVariant variant;
        bool adaptive = false;
        std::unique_ptr<vk::ComputePipeline> pipeline;
    };
    std::vector<CachedPipeline> pipelines_;
    std::optional<BakeChoices> bakeChoices_;  // SetBakeChoices
};

}  // namespace aperture
