// Runs the megakernel over the film in batches until a sample or time budget is spent, and
// collects the counters the stats file reports.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "tracer/render/gpu_scene.h"
#include "tracer/render/kernel_features.h"
#include "tracer/scene/camera.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/compute_pipeline.h"
#include "tracer/vk/context.h"

namespace aperture {

struct RenderSettings {
    int width = 0;
    int height = 0;
    int64_t spp = 1;          // samples per pixel to reach (upper bound with a time limit)
    int64_t firstSample = 0;  // sample indices [firstSample, firstSample + spp): a chunk of a
                              // larger render (multi-device); the RNG stream is the index
    double timeLimit = 0.0;   // seconds; 0 = none
    uint32_t seed = 0;
    uint32_t maxDepth = 8;    // scattering events per path
    uint32_t integrator = gpu::kIntegratorPath;  // gpu::kIntegrator*
    double targetBatchSeconds = 0.2;  // each submit stays well under a second
    uint32_t injectNanEvery = 0;      // tests only: make every n-th sample index NaN
    // Wavefront integrator only (tracer/render/wavefront_tracer.h):
    uint32_t compaction = 2;      // gpu::kCompaction* (wavefront/wf_types.h): 0 none,
                                  // 1 atomic, 2 subgroup (default), 3 scan
    uint32_t wavefrontPaths = 0;  // path slots in flight; 0 = min(samples of a batch, 2^20)
    KernelChoice kernel = KernelChoice::Auto;  // how the megakernel is built (kernel_features.h)
    // Where the megakernel reads shapes and materials (geometry_placement.h); a scene that
    // does not fit runs with Storage (VariantFor().geometry, GeometryMisfit say so).
    GeometryPlacement geometry = GeometryPlacement::Storage;
    RegenerateChoice regenerate = RegenerateChoice::Auto;  // megakernel path regeneration
    // Megakernel only (tracer/render/sampler_choice.h): where the random numbers come from,
    // how emitters are sampled, and the samples per pixel the stratified sampler stratifies
    // (0 = firstSample + spp; a multi-device render sets its total).
    uint32_t sampler = gpu::kSamplerIndependent;
    uint32_t lightSampling = gpu::kLightSamplingArea;
    int64_t samplerSamples = 0;
};

/// Per-pixel sums of a render: sum.rgb radiance, sum.a finite samples; sumSq.rgb squares.
struct FilmSums {
    int width = 0;
    int height = 0;
    int64_t spp = 0;  // samples taken per pixel (finite or not)
    std::vector<glm::vec4> sum;
    std::vector<glm::vec4> sumSq;
};

struct RenderStats {
    double seconds = 0.0;  // wall time of the batches, excluding set-up and read-back
    uint64_t rays = 0;
    uint64_t nonFiniteSamples = 0;
    std::vector<uint64_t> pathLengthHistogram;  // see GpuCounters::pathLength
    int batches = 0;
    // Wavefront integrator only: GPU seconds per stage from timestamp queries, in kernel
    // order (generate, extend, shade, compact, accumulate), their sum, and the paths
    // extended in each iteration of a batch (summed over batches).
    std::vector<std::pair<std::string, double>> stageSeconds;
    double gpuSeconds = 0.0;
    std::vector<uint64_t> pathsPerIteration;

    /// Paths alive at bounce b: those that hit more than b surfaces.
    std::vector<uint64_t> PathsAlivePerBounce() const;
};

/// Called after each batch with the samples per pixel done so far and the elapsed seconds.
using ProgressFn = std::function<void(int64_t sppDone, double seconds)>;

class PathTracer {
public:
    PathTracer(vk::Context& ctx, const GpuSceneData& scene);

    /// The pipeline Render uses for these settings and this camera. Throws std::runtime_error
    /// when settings.kernel is Baked and the scene cannot be baked (CanBake says why).
    KernelVariant VariantFor(const RenderSettings& settings, const CameraBasis& camera) const;

    /// Why this scene cannot use `placement` on this device (empty: it can).
    std::string GeometryMisfit(GeometryPlacement placement) const;

    /// Renders one image. Stops early, after the current batch, when *stop becomes true.
    FilmSums Render(const RenderSettings& settings, const CameraBasis& camera,
                    const ProgressFn& progress, const std::atomic<bool>* stop, RenderStats* stats);

private:
    vk::ComputePipeline& PipelineFor(const KernelVariant& variant);

    vk::Context& ctx_;
    glm::dvec3 origin_;  // GpuSceneData::origin: cameras are shifted by it
    uint32_t topIsLeafConstant_;  // specialization: the top level is one leaf, so loop
    uint32_t motionBlurConstant_;  // specialization: something moves during the shutter
    uint32_t shapeCount_;
    uint32_t materialCount_;
    uint32_t emitterCount_;
    vk::Buffer shapes_;
    vk::Buffer materials_;
    // Always bound (the kernel declares them); filled when the scene fits the arrays.
    vk::Buffer uniformShapes_;
    vk::Buffer uniformMaterials_;
    vk::Buffer emitters_;
    vk::Buffer topNodes_;
    vk::Buffer topShapes_;
    vk::Buffer meshNodes_;
    vk::Buffer triangles_;
    vk::Buffer triangleNormals_;
    vk::Buffer emitterCdf_;
    vk::Buffer shapeMotion_;   // GpuShapeMotion per shape; a dummy without motion blur
    vk::Buffer cameraMotion_;  // GpuCameraMotion; a dummy without motion blur
    std::span<const uint32_t> kernel_;
    KernelFeatures sceneFeatures_;
    std::string cannotBake_;  // empty: the scene can be baked (baked_kernel.h)
    std::unique_ptr<GpuSceneData> bakeScene_;  // kept for the baked kernel, compiled on first use
    // Built on first use: a render with and one without a lens need different pipelines.
    std::vector<std::pair<KernelVariant, std::unique_ptr<vk::ComputePipeline>>> pipelines_;
};

}  // namespace aperture
