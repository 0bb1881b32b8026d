#include "tracer/renderers/megakernel/megakernel_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "shaders/megakernel_glsl_sources.h"
#include "shaders/path_trace_meshes_spv.h"
#include "shaders/path_trace_spv.h"
#include "tracer/kernels/baked_kernel.h"
#include "tracer/kernels/push_constants.h"
#include "tracer/render/batch_loop.h"
#include "tracer/render/batching.h"
#include "tracer/render/film.h"
#include "tracer/render/film_checkpoint.h"
#include "tracer/vk/device_fault.h"
#include "tracer/vk/gpu_timer.h"
#include "tracer/vk/vk_check.h"

namespace aperture {

RendererSupport MegakernelSupport() {
    return {
        .kernelChoice = true,
        .geometryPlacement = true,
        .regenerate = true,
        .compaction = false,    // no queue of paths to compact
        .materialSort = false,  // no queue to sort
        .pathSlots = false,     // no pool: a thread per pixel sample
        .motionBlur = true,
        .sampler = true,
        .lightSampling = true,
    };
}

RenderReport MegakernelRenderer::Report(const RenderSettings& settings, const CameraBasis& camera,
                                        const RenderStats&) const {
    const KernelVariant variant = VariantFor(settings, camera);
    return {.kernel = variant.Name(),
            .geometry = variant.geometry,
            .regeneratePaths = variant.regeneratePaths};
}

namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

// The kernel without triangle code for scenes of cubes and spheres only.
std::span<const uint32_t> KernelFor(const GpuSceneData& scene) {
    if (scene.meshes->triangles.empty())
        return {kPathTraceSpv, sizeof(kPathTraceSpv) / sizeof(uint32_t)};
    return {kPathTraceMeshesSpv, sizeof(kPathTraceMeshesSpv) / sizeof(uint32_t)};
}

// Makes one batch's shader writes visible to the next batch and to transfers.
void ComputeBarrier(VkCommandBuffer cmd, VkAccessFlags dstAccess, VkPipelineStageFlags dstStage) {
    const VkMemoryBarrier barrier{
        .sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
        .srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT,
        .dstAccessMask = dstAccess,
    };
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         dstStage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

}  // namespace

MegakernelRenderer::MegakernelRenderer(vk::Context& ctx, const GpuSceneData& scene)
    : ctx_(ctx),
      origin_(scene.origin),
      kernels_(scene),
      shapeCount_(uint32_t(scene.shapes.size())),
      materialCount_(uint32_t(scene.materials.size())),
      emitterCount_(uint32_t(scene.emitters.size())),
      buffers_(ctx, scene),
      kernel_(KernelFor(scene)) {}

std::string MegakernelRenderer::GeometryMisfit(GeometryPlacement placement) const {
    return kernels_.GeometryMisfit(placement, ctx_.Limits());
}

KernelVariant MegakernelRenderer::VariantFor(const RenderSettings& s,
                                             const CameraBasis& camera) const {
    const bool regenerate = RegeneratesPaths(s.regenerate, ctx_.Info().type, s.maxDepth);
    KernelVariant v = kernels_.VariantFor(s.kernel, s.geometry, regenerate, camera, ctx_.Limits(),
                                          s.sampler, s.lightSampling);
    v.workgroupCounters = WorkgroupCountersPay(ctx_.Info().type);
    return v;
}

std::vector<vk::PipelineStatistic> MegakernelRenderer::PipelineStatistics(
    const RenderSettings& s, const CameraBasis& camera) {
    return PipelineFor(VariantFor(s, camera)).Statistics();
}

vk::ComputePipeline& MegakernelRenderer::PipelineFor(const KernelVariant& variant) {
    for (auto& [v, pipeline] : pipelines_) {
        if (v == variant)
            return *pipeline;
    }
    const SpecializationValues values = kernels_.Values(variant);
    std::vector<uint32_t> baked;
    if (variant.kind == KernelChoice::Baked)
        baked = kernels_.BakedSpirv(shaders::kMegakernelGlslSources, "path_trace.comp",
                                    RecordSelectsPay(ctx_.Info().type));
    const std::span<const uint32_t> spirv =
        baked.empty() ? kernel_ : std::span<const uint32_t>(baked);
    pipelines_.emplace_back(
        variant, std::make_unique<vk::ComputePipeline>(ctx_, spirv, gpu::kBindingCount,
                                                       uint32_t(sizeof(gpu::GpuPushConstants)),
                                                       values, gpu::kUniformBindingCount));
    return *pipelines_.back().second;
}

FilmSums MegakernelRenderer::Render(const RenderSettings& s, const CameraBasis& camera,
                                    const ProgressFn& progress, const std::atomic<bool>* stop,
                                    RenderStats* stats) {
    const size_t pixels = size_t(s.width) * size_t(s.height);
    const VkDeviceSize filmBytes = pixels * sizeof(glm::vec4);
    const VkBufferUsageFlags filmUsage =
        kStorage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    vk::Buffer sum(ctx_, filmBytes, filmUsage, vk::MemoryKind::Device);
    vk::Buffer sumSq(ctx_, filmBytes, filmUsage, vk::MemoryKind::Device);
    vk::Buffer counters(ctx_, sizeof(gpu::GpuCounters), filmUsage, vk::MemoryKind::Device);
    vk::Buffer countersHost(ctx_, sizeof(gpu::GpuCounters), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            vk::MemoryKind::Readback);
    vk::ComputePipeline& pipeline = PipelineFor(VariantFor(s, camera));
    pipeline.BindBuffers(buffers_.Bindings(sum.Handle(), sumSq.Handle(), counters.Handle()));
    ctx_.Submit([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, sum.Handle(), 0, VK_WHOLE_SIZE, 0);
        vkCmdFillBuffer(cmd, sumSq.Handle(), 0, VK_WHOLE_SIZE, 0);
    });

    gpu::GpuPushConstants pc = RenderPushConstants(camera, s, origin_, shapeCount_, emitterCount_);
    const uint32_t groupsX = (uint32_t(s.width) + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize;
    const uint32_t groupsY = (uint32_t(s.height) + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize;

    RenderStats local;
    local.pathLengthHistogram.assign(gpu::kPathLengthBins, 0);
    const int64_t maxBatch = MaxBatchForRayCounter(pixels, s.maxDepth);
    vk::GpuTimer batchTimer(ctx_);  // the GPU clock the wavefront's stats use too
    // One dispatch per batch: every pixel's `count` samples from sample index `done` on.
    auto runBatch = [&](int64_t done, int64_t count) {
        pc.firstSample = uint32_t(s.firstSample + done);  // the shader's sample index (32-bit)
        pc.sampleCount = uint32_t(count);
        ctx_.Submit([&](VkCommandBuffer cmd) {
            vkCmdFillBuffer(cmd, counters.Handle(), 0, VK_WHOLE_SIZE, 0);
            ComputeBarrier(cmd, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                           VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
            batchTimer.Begin(cmd);
            pipeline.Dispatch(cmd, &pc, groupsX, groupsY);
            batchTimer.End(cmd);
            ComputeBarrier(cmd, VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
            const VkBufferCopy region{.size = sizeof(gpu::GpuCounters)};
            vkCmdCopyBuffer(cmd, counters.Handle(), countersHost.Handle(), 1, &region);
        });
        if (batchTimer.Supported())
            local.gpuSeconds += batchTimer.Seconds();
        countersHost.Invalidate();
        gpu::GpuCounters c;
        std::memcpy(&c, countersHost.Mapped(), sizeof(c));
        AddBatchCounters(c, local);
    };
    // The batch loop's error path: a lost device or exhausted memory mid-render returns the
    // last host checkpoint of the film, as an interrupted render returns what it has.
    FilmCheckpoint checkpoint;
    try {
        const int64_t done = RunBatchLoop(ctx_, s, maxBatch, progress, stop, sum, sumSq, checkpoint,
                                          local, runBatch);
        if (stats)
            *stats = local;
        return DownloadFilmSums(ctx_, sum, sumSq, s.width, s.height, done);
    } catch (const vk::DeviceFault& fault) {
        return checkpoint.Recover(fault, stats);  // rethrows when nothing was accumulated yet
    }
}

}  // namespace aperture
