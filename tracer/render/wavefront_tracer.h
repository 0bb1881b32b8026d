// The wavefront integrator (issue 6): the megakernel's estimator split into kernels that each
// run over a queue of paths: setup (queue sizes and indirect dispatch arguments, on the GPU),
// generate (camera paths into free slots, regenerating finished ones until the batch's
// samples are all started), extend (nearest hit), shade (emission with MIS, next-event
// estimation with an inline shadow ray, BSDF sampling, Russian roulette, media), compact
// (four variants, RenderSettings::compaction) and, once per batch, accumulate (per-sample
// radiance into the film sums in sample order, so the sums have the megakernel's shape and
// do not depend on the order paths finish in). Path state is structure-of-arrays in storage
// buffers (kBytesPerPath). Motion blur is not supported: the scene's frame-F shapes are used.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "tracer/render/gpu_scene.h"
#include "tracer/render/path_tracer.h"
#include "tracer/scene/camera.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/compute_pipeline.h"
#include "tracer/vk/context.h"

namespace aperture {

/// "none", "atomic", "subgroup", "scan" to gpu::kCompaction*; false for an unknown name.
bool ParseCompaction(const std::string& name, uint32_t* compaction);
const char* CompactionName(uint32_t compaction);

/// One line for the log: GPU time, each stage's share of it (compaction's among them) and
/// the paths in flight of the first iterations.
std::string DescribeWavefrontStats(const RenderSettings& settings, const RenderStats& stats);

class WavefrontTracer {
public:
    /// Path state per slot (origin, direction, throughput, info, barycentrics) plus flag,
    /// two queue entries and a free-list entry.
    static constexpr uint32_t kStateBytesPerPath = 72;
    static constexpr uint32_t kBytesPerPath = kStateBytesPerPath + 16;
    /// Stage names, in the order of RenderStats::stageSeconds.
    static constexpr std::array<const char*, 5> kStageNames = {"generate", "extend", "shade", "compact",
                                                               "accumulate"};

    WavefrontTracer(vk::Context& ctx, const GpuSceneData& scene);
    ~WavefrontTracer();

    /// Same contract as PathTracer::Render; also fills stats->stageSeconds, gpuSeconds and
    /// pathsPerIteration. Throws std::invalid_argument for an unknown compaction.
    FilmSums Render(const RenderSettings& settings, const CameraBasis& camera,
                    const ProgressFn& progress, const std::atomic<bool>* stop, RenderStats* stats);

private:
    struct Pipelines;
    Pipelines& PipelinesFor(uint32_t compaction);

    vk::Context& ctx_;
    glm::dvec3 origin_;
    bool meshes_;
    uint32_t topIsLeaf_;
    uint32_t shapeCount_;
    uint32_t emitterCount_;
    vk::Buffer shapes_;
    vk::Buffer materials_;
    vk::Buffer emitters_;
    vk::Buffer topNodes_;
    vk::Buffer topShapes_;
    vk::Buffer meshNodes_;
    vk::Buffer triangles_;
    vk::Buffer triangleNormals_;
    vk::Buffer emitterCdf_;
    std::array<std::unique_ptr<Pipelines>, 4> pipelines_;  // by compaction, made on first use
};

}  // namespace aperture
