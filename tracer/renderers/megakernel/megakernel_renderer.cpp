#include "tracer/renderers/megakernel/megakernel_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "shaders/megakernel_glsl_sources.h"
#include "shaders/path_trace_meshes_spv.h"
#include "shaders/path_trace_spv.h"
#include "tracer/kernels/baked_kernel.h"
#include "tracer/kernels/push_constants.h"
#include "tracer/render/batch_loop.h"
#include "tracer/render/batching.h"
#include "tracer/render/film.h"
#include "tracer/render/film_checkpoint.h"
#include "tracer/renderers/megakernel/adaptive_sampling.h"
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
        .adaptive = true,
    };
}

RenderReport MegakernelRenderer::Report(const RenderSettings& settings, const CameraBasis& camera,
                                        const RenderStats& stats) const {
    const KernelVariant variant = VariantFor(settings, camera);
    RenderReport report{.kernel = variant.Name(),
                        .geometry = variant.geometry,
                        .regeneratePaths = variant.regeneratePaths};
    if (const AdaptiveStats& a = stats.adaptive; a.pilotSpp > 0) {
        report.notes.push_back("adaptive: a pilot of " + std::to_string(a.pilotSpp) +
                               " spp (not in the image), then " + std::to_string(a.minCount) +
                               " / " + std::to_string(a.medianCount) + " / " +
                               std::to_string(a.maxCount) +
                               " samples per pixel (min / median / max)");
    }
    return report;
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
      kernel_(KernelFor(scene)),
      noSampleEnd_(ctx, sizeof(uint32_t), kStorage, vk::MemoryKind::Device) {}

std::string MegakernelRenderer::GeometryMisfit(GeometryPlacement placement) const {
    return kernels_.GeometryMisfit(placement, ctx_.Limits());
}

KernelVariant MegakernelRenderer::VariantFor(const RenderSettings& s,
                                             const CameraBasis& camera) const {
    const bool regenerate = RegeneratesPaths(s.regenerate, ctx_.Info().type, s.maxDepth);
    KernelVariant v = kernels_.VariantFor(s.kernel, s.geometry, regenerate, camera, ctx_.Limits(),
                                          s.sampler, s.lightSampling);
    v.workgroupCounters = WorkgroupCountersPay(ctx_.Info().type);
    v.reuseLightDensity = LightDensityReusePays(ctx_.Info().type);
    v.bake = bakeChoices_.value_or(BakeChoicesFor(ctx_.Info().type));
    return v;
}

std::vector<vk::PipelineStatistic> MegakernelRenderer::PipelineStatistics(
    const RenderSettings& s, const CameraBasis& camera) {
    return PipelineFor(VariantFor(s, camera), s.adaptive).Statistics();
}

vk::ComputePipeline& MegakernelRenderer::PipelineFor(const KernelVariant& variant, bool adaptive) {
    for (CachedPipeline& c : pipelines_) {
        if (c.variant == variant && c.adaptive == adaptive)
            return *c.pipeline;
    }
    SpecializationValues values = kernels_.Values(variant);
    values[gpu::kSpecAdaptive] = adaptive ? 1u : 0u;
    std::vector<uint32_t> baked;
    if (variant.kind == KernelChoice::Baked)
        baked =
            kernels_.BakedSpirv(shaders::kMegakernelGlslSources, "path_trace.comp", variant.bake);
    const std::span<const uint32_t> spirv =
        baked.empty() ? kernel_ : std::span<const uint32_t>(baked);
    // The sample ends are the one storage buffer after the uniform ones (kBindingSampleEnd).
    pipelines_.push_back(
        {variant, adaptive,
         std::make_unique<vk::ComputePipeline>(ctx_, spirv, gpu::kBindingCount,
                                               uint32_t(sizeof(gpu::GpuPushConstants)), values,
                                               gpu::kUniformBindingCount, 1u)});
    return *pipelines_.back().pipeline;
}

void MegakernelRenderer::Bind(vk::ComputePipeline& pipeline, const vk::Buffer& sum,
                              const vk::Buffer& sumSq, const vk::Buffer& counters,
                              const vk::Buffer& sampleEnd) const {
    static_assert(gpu::kBindingSampleEnd == gpu::kBindingCount + gpu::kUniformBindingCount);
    std::array<VkBuffer, gpu::kBindingSampleEnd + 1> b{};
    const auto scene = buffers_.Bindings(sum.Handle(), sumSq.Handle(), counters.Handle());
    std::copy(scene.begin(), scene.end(), b.begin());
    b[gpu::kBindingSampleEnd] = sampleEnd.Handle();
    pipeline.BindBuffers(b);
}

FilmSums MegakernelRenderer::Render(const RenderSettings& s, const CameraBasis& camera,
                                    const ProgressFn& progress, const std::atomic<bool>* stop,
                                    RenderStats* stats) {
    const int64_t pilotSpp = s.adaptive ? AdaptivePilotSpp(s.spp) : 0;
    if (s.adaptive && pilotSpp == 0)
        throw std::invalid_argument("--adaptive needs at least " + std::to_string(kMinAdaptiveSpp) +
                                    " samples per pixel, got " + std::to_string(s.spp));
    if (s.adaptive && s.timeLimit > 0.0)
        throw std::invalid_argument(
            "--adaptive does not work with --time-limit: the counts are fixed for the budget");
    const size_t pixels = size_t(s.width) * size_t(s.height);
    const VkDeviceSize filmBytes = pixels * sizeof(glm::vec4);
    const VkBufferUsageFlags filmUsage =
        kStorage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    vk::Buffer sum(ctx_, filmBytes, filmUsage, vk::MemoryKind::Device);
    vk::Buffer sumSq(ctx_, filmBytes, filmUsage, vk::MemoryKind::Device);
    vk::Buffer counters(ctx_, sizeof(gpu::GpuCounters), filmUsage, vk::MemoryKind::Device);
    vk::Buffer countersHost(ctx_, sizeof(gpu::GpuCounters), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            vk::MemoryKind::Readback);
    // Adaptive: the pilot's dispatches stop every pixel at the pilot's end; after it, each at
    // its own count's (the kernel reads the ends in both phases).
    vk::Buffer sampleEnd;
    if (s.adaptive) {
        const std::vector<uint32_t> pilotEnd(pixels, uint32_t(s.firstSample + pilotSpp));
        sampleEnd =
            vk::CreateDeviceBuffer(ctx_, pilotEnd.data(), pixels * sizeof(uint32_t), kStorage);
    }
    vk::ComputePipeline& pipeline = PipelineFor(VariantFor(s, camera), s.adaptive);
    Bind(pipeline, sum, sumSq, counters, s.adaptive ? sampleEnd : noSampleEnd_);
    auto clearFilm = [&] {
        ctx_.Submit([&](VkCommandBuffer cmd) {
            vkCmdFillBuffer(cmd, sum.Handle(), 0, VK_WHOLE_SIZE, 0);
            vkCmdFillBuffer(cmd, sumSq.Handle(), 0, VK_WHOLE_SIZE, 0);
        });
    };
    clearFilm();

    gpu::GpuPushConstants pc = RenderPushConstants(camera, s, origin_, shapeCount_, emitterCount_);
    const uint32_t groupsX = (uint32_t(s.width) + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize;
    const uint32_t groupsY = (uint32_t(s.height) + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize;

    RenderStats local;
    local.pathLengthHistogram.assign(gpu::kPathLengthBins, 0);
    const int64_t maxBatch = MaxBatchForRayCounter(pixels, s.maxDepth);
    vk::GpuTimer batchTimer(ctx_);       // the GPU clock the wavefront's stats use too
    int64_t phaseFirst = s.firstSample;  // adaptive: the pilot's first index, then the rest's
    // One dispatch per batch: every pixel's `count` samples from sample index `done` on (under
    // --adaptive, those below the pixel's end).
    auto runBatch = [&](int64_t done, int64_t count) {
        pc.firstSample = uint32_t(phaseFirst + done);  // the shader's sample index (32-bit)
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
    // Adaptive: the counts after the pilot, and the samples per pixel spent (pilot included,
    // averaged over the pixels) once the rest's batches reach sample `done` of its phase.
    std::vector<uint32_t> counts;
    bool restPhase = false;
    auto SppSpent = [&](int64_t done) {
        uint64_t samples = 0;
        for (uint32_t c : counts)
            samples += uint64_t(std::min<int64_t>(c, done));
        return pilotSpp + int64_t(samples / pixels);
    };
    try {
        if (!s.adaptive) {
            const int64_t done = RunBatchLoop(ctx_, s, maxBatch, progress, stop, sum, sumSq,
                                              checkpoint, local, runBatch);
            if (stats)
                *stats = local;
            return DownloadFilmSums(ctx_, sum, sumSq, s.width, s.height, done);
        }
        // Adaptive, the pilot: sample indices [first, first + pilot) of every pixel, spent on
        // the counts alone (adaptive_sampling.h says why they are not in the image).
        RenderSettings phase = s;
        phase.spp = pilotSpp;
        const int64_t pilotDone = RunBatchLoop(ctx_, phase, maxBatch, progress, stop, sum, sumSq,
                                               checkpoint, local, runBatch);
        if (pilotDone < pilotSpp) {  // stopped: the pilot is a plain image of pilotDone spp
            if (stats)
                *stats = local;
            return DownloadFilmSums(ctx_, sum, sumSq, s.width, s.height, pilotDone);
        }
        const double pilotSeconds = local.seconds;
        const double t0 = NowSeconds();
        counts = AllocateAdaptiveSamples(
            DownloadFilmSums(ctx_, sum, sumSq, s.width, s.height, pilotSpp), s.spp - pilotSpp);
        std::vector<uint32_t> ends(pixels);
        int64_t maxCount = 0;
        for (size_t i = 0; i < pixels; ++i) {
            ends[i] = uint32_t(s.firstSample + pilotSpp + counts[i]);
            maxCount = std::max<int64_t>(maxCount, counts[i]);
        }
        sampleEnd = vk::CreateDeviceBuffer(ctx_, ends.data(), pixels * sizeof(uint32_t), kStorage);
        Bind(pipeline, sum, sumSq, counters, sampleEnd);
        clearFilm();
        checkpoint = FilmCheckpoint();  // the pilot's copy is not this image
        local.adaptive = SummarizeAdaptive(pilotSpp, counts);
        const double setupSeconds = NowSeconds() - t0;  // the read-back and the counts: paid
        // The rest: indices from first + pilot on, each pixel up to its end, in batches until
        // the largest count is done.
        phase.firstSample = s.firstSample + pilotSpp;
        phase.spp = maxCount;
        phaseFirst = phase.firstSample;
        restPhase = true;
        ProgressFn restProgress;
        if (progress) {
            restProgress = [&](int64_t done, double seconds) {
                progress(SppSpent(done), pilotSeconds + setupSeconds + seconds);
            };
        }
        const int64_t restDone = RunBatchLoop(ctx_, phase, maxBatch, restProgress, stop, sum, sumSq,
                                              checkpoint, local, runBatch);
        local.seconds += pilotSeconds + setupSeconds;
        if (stats)
            *stats = local;
        return DownloadFilmSums(ctx_, sum, sumSq, s.width, s.height, SppSpent(restDone));
    } catch (const vk::DeviceFault& fault) {
        FilmSums film = checkpoint.Recover(fault, stats);  // rethrows when nothing was copied yet
        if (restPhase)
            film.spp = SppSpent(film.spp);
        return film;
    }
}

}  // namespace aperture
