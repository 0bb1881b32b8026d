#include "tracer/renderers/wavefront/wavefront_renderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "shaders/shared/gpu_types.h"
#include "shaders/wavefront_glsl_sources.h"
#include "shaders/wf_accumulate_spv.h"
#include "shaders/wf_compact_scan_spv.h"
#include "shaders/wf_compact_spv.h"
#include "shaders/wf_extend_meshes_spv.h"
#include "shaders/wf_extend_spv.h"
#include "shaders/wf_generate_spv.h"
#include "shaders/wf_setup_spv.h"
#include "shaders/wf_shade_meshes_spv.h"
#include "shaders/wf_shade_spv.h"
#include "shaders/wf_sort_spv.h"
#include "tracer/kernels/baked_kernel.h"
#include "tracer/kernels/push_constants.h"
#include "tracer/render/batch_loop.h"
#include "tracer/render/batching.h"
#include "tracer/render/film.h"
#include "tracer/render/film_checkpoint.h"
#include "tracer/render/stage_timer.h"
#include "tracer/renderers/wavefront/wavefront_frame.h"
#include "tracer/renderers/wavefront/wavefront_stages.h"
#include "tracer/renderers/wavefront/wavefront_traffic.h"
#include "tracer/renderers/wavefront/wf_types.h"
#include "tracer/vk/gpu_timer.h"
#include "tracer/vk/vk_check.h"

namespace aperture {

uint32_t DefaultCompaction(VkPhysicalDeviceType device) {
    // Measured on an H100 (docs/performance.md): scan's queue in slot order ran 1.1-1.9x the
    // appending variants on every benchmark scene; on lavapipe its pass over every slot and
    // its barriers (run as coroutines there) cost more than the order saves.
    return device == VK_PHYSICAL_DEVICE_TYPE_CPU ? gpu::kCompactionSubgroup : gpu::kCompactionScan;
}

uint32_t DefaultPathSlots(VkPhysicalDeviceType device) {
    // On the H100 the scan variant ran the sample scene 1.17x faster with 2^22 slots than with
    // 2^20: a quarter of the iterations, each with its fixed cost of seven dispatches.
    return device == VK_PHYSICAL_DEVICE_TYPE_CPU ? uint32_t(1) << 20 : uint32_t(1) << 22;
}

WavefrontRenderer::WavefrontRenderer(vk::Context& ctx, const GpuSceneData& scene)
    : ctx_(ctx),
      origin_(scene.origin),
      kernels_(scene),
      shapeCount_(uint32_t(scene.shapes.size())),
      emitterCount_(uint32_t(scene.emitters.size())),
      buffers_(ctx, scene) {}

WavefrontRenderer::~WavefrontRenderer() = default;

// What the wavefront honours. When its kernels learn a megakernel feature, flip its line: the
// options table's checks (apps/render_options.cpp) and the viewer follow this table.
RendererSupport WavefrontSupport() {
    return {
        .kernelChoice = true,  // the stage kernels are built as the megakernel is
        .geometryPlacement = true,
        .regenerate = false,  // --regenerate: generate always refills free slots
        .compaction = true,
        .materialSort = true,
        .pathSlots = true,
        .motionBlur = true,
        .sampler = true,        // the path state keeps the sampler's stream (wf_path_state.glsl)
        .lightSampling = true,  // lib/path_vertex.glsl's, shared
        .adaptive = false,      // the queues have no per-pixel sample end (megakernel only)
    };
}

RenderReport WavefrontRenderer::Report(const RenderSettings& settings, const CameraBasis& camera,
                                       const RenderStats& stats) const {
    const KernelVariant variant = VariantFor(settings, camera);
    RenderReport report{.kernel = "wavefront " + variant.Name(), .geometry = variant.geometry};
    report.notes.push_back(DescribeWavefrontStats(CompactionFor(settings), stats));
    if (settings.materialSort != gpu::kMaterialSortOff)
        report.notes.push_back(DescribeBinTotals(BinTotals()));
    return report;
}

KernelVariant WavefrontRenderer::VariantFor(const RenderSettings& s,
                                            const CameraBasis& camera) const {
    KernelVariant v = kernels_.VariantFor(s.kernel, s.geometry, false, camera, ctx_.Limits(),
                                          s.sampler, s.lightSampling);
    v.workgroupCounters = WorkgroupCountersPay(ctx_.Info().type);
    v.bake = bakeChoices_.value_or(BakeChoicesFor(ctx_.Info().type));
    return v;
}

WavefrontRenderer::Pipelines& WavefrontRenderer::PipelinesFor(const PipelineKey& key) {
    const uint32_t compaction = key.compaction, sort = key.sort;
    if (compaction >= gpu::kCompactionCount) {
        throw std::invalid_argument("unknown compaction variant " + std::to_string(compaction));
    }
    if (sort >= gpu::kMaterialSortCount)
        throw std::invalid_argument("unknown material sort " + std::to_string(sort));
    if (sort != gpu::kMaterialSortOff && compaction == gpu::kCompactionNone) {
        // Without compaction there is no queue: every kernel runs over all slots, and a list
        // of the live slots grouped by bin would be a compaction of its own.
        throw std::invalid_argument(std::string("material sort '") + MaterialSortName(sort) +
                                    "' needs a queue of live paths: use it with compaction atomic, "
                                    "subgroup or scan, not none");
    }
    for (auto& [k, pipes] : pipelines_) {
        if (k == key)
            return *pipes;
    }
    auto p = std::make_unique<Pipelines>();
    // The megakernel's constants (KernelSpecialization), then the wavefront's own.
    SpecializationValues values = kernels_.Values(key.variant);
    values[gpu::kSpecCompaction] = compaction;
    values[gpu::kSpecMaterialSort] = sort;
    const uint32_t push = uint32_t(sizeof(gpu::GpuPushConstants));
    auto make = [&](std::span<const uint32_t> spirv) {
        return std::make_unique<vk::ComputePipeline>(
            ctx_, spirv, gpu::kBindingCount, push, std::span<const uint32_t>(values),
            gpu::kUniformBindingCount, gpu::kWfBindingCount - gpu::kWfBindingFirst);
    };
    const bool meshes = kernels_.HasMeshes();
    const bool baked = key.variant.kind == KernelChoice::Baked;
    p->setup = make(Spirv(kWfSetupSpv));
    p->generate = make(Spirv(kWfGenerateSpv));
    // The baked scene's loops replace the one-leaf loop in extend and in shade's shadow ray.
    const std::vector<uint32_t> extend =
        baked ? kernels_.BakedSpirv(shaders::kWavefrontGlslSources, "wf_extend.comp",
                                    key.variant.bake)
              : std::vector<uint32_t>{};
    const std::vector<uint32_t> shade =
        baked
            ? kernels_.BakedSpirv(shaders::kWavefrontGlslSources, "wf_shade.comp", key.variant.bake)
            : std::vector<uint32_t>{};
    p->extend = make(baked    ? std::span<const uint32_t>(extend)
                     : meshes ? Spirv(kWfExtendMeshesSpv)
                              : Spirv(kWfExtendSpv));
    p->shade = make(baked    ? std::span<const uint32_t>(shade)
                    : meshes ? Spirv(kWfShadeMeshesSpv)
                             : Spirv(kWfShadeSpv));
    p->accumulate = make(Spirv(kWfAccumulateSpv));
    if (compaction == gpu::kCompactionScan) {
        for (uint32_t phase = 0; phase < 3; ++phase) {
            values[gpu::kSpecScanPhase] = phase;
            p->scan[phase] = make(Spirv(kWfCompactScanSpv));
        }
        values[gpu::kSpecScanPhase] = 0;
    } else {
        p->compact = make(Spirv(kWfCompactSpv));
    }
    if (sort != gpu::kMaterialSortOff)
        p->sort = make(Spirv(kWfSortSpv));
    pipelines_.emplace_back(key, std::move(p));
    return *pipelines_.back().second;
}

uint32_t WavefrontRenderer::CompactionFor(const RenderSettings& s) const {
    return s.compaction.value_or(DefaultCompaction(ctx_.Info().type));
}

uint64_t WavefrontRenderer::MaxBatchSamples() const {
    // CPU devices keep a batch small (a batch is also the film's checkpoint granularity);
    // GPUs take batches as large as one allocation allows, so that each batch's tail, the
    // iterations that finish its last paths with few lanes busy, is paid for fewer times.
    const uint64_t cpu = uint64_t(1) << 22, gpu = uint64_t(1) << 26;
    if (ctx_.Info().type == VK_PHYSICAL_DEVICE_TYPE_CPU)
        return cpu;
    return std::clamp<uint64_t>(ctx_.MaxMemoryAllocationSize() / 16, cpu, gpu);
}

FilmSums WavefrontRenderer::RenderBatches(const RenderSettings& s, const CameraBasis& camera,
                                          const ProgressFn& progress, const std::atomic<bool>* stop,
                                          RenderStats* stats, FilmCheckpoint& checkpoint) {
    const uint32_t compaction = CompactionFor(s);
    Pipelines& pipes = PipelinesFor(
        {.variant = VariantFor(s, camera), .compaction = compaction, .sort = s.materialSort});
    const bool compacted = compaction != gpu::kCompactionNone;
    const bool sorted = s.materialSort != gpu::kMaterialSortOff;
    binTotals_.fill(0);
    const uint64_t pixels = uint64_t(s.width) * uint64_t(s.height);
    // Samples of one batch: their radiance is kept until accumulate; the 32-bit ray counter
    // must not wrap (at most 2 rays per bounce plus the camera ray per sample).
    const int64_t maxBatch = std::clamp<int64_t>(
        std::min(int64_t(MaxBatchSamples() / pixels), MaxBatchForRayCounter(pixels, s.maxDepth)), 1,
        std::max<int64_t>(s.spp, 1));
    const uint64_t maxSamples = pixels * uint64_t(maxBatch);
    const uint32_t pool = uint32_t(std::min<uint64_t>(
        s.wavefrontPaths > 0 ? s.wavefrontPaths : DefaultPathSlots(ctx_.Info().type), maxSamples));

    Frame frame(ctx_, pool, maxSamples, pixels, sorted);
    const auto bindings = frame.Bindings(buffers_);
    for (vk::ComputePipeline* p : pipes.All())
        p->BindBuffers(bindings);
    ctx_.Submit([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, frame.sum.Handle(), 0, VK_WHOLE_SIZE, 0);
        vkCmdFillBuffer(cmd, frame.sumSq.Handle(), 0, VK_WHOLE_SIZE, 0);
    });
    CaptureCopy capture(ctx_, sorted ? capture_ : nullptr, pool);
    capture_ = nullptr;

    gpu::GpuPushConstants pc = RenderPushConstants(camera, s, origin_, shapeCount_, emitterCount_);
    RenderStats local;
    local.pathLengthHistogram.assign(gpu::kPathLengthBins, 0);
    local.pathsPerIteration.assign(gpu::kWfTrackedIterations, 0);
    double stageSeconds[kStages] = {};
    WavefrontWork work;
    const uint32_t firstIterations = s.maxDepth + 1;  // every path ends within maxDepth + 1
    const uint32_t maxIterations = std::max<uint32_t>(firstIterations, 64);
    StageTimer timer(ctx_, 8 + 8 * maxIterations, kStages);
    vk::GpuTimer batchTimer(ctx_);
    Stages stages{.pipes = pipes,
                  .frame = frame,
                  .timer = timer,
                  .pc = pc,
                  .compaction = compaction,
                  .sorted = sorted};

    auto runBatch = [&](int64_t done, int64_t count) {
        pc.firstSample = uint32_t(s.firstSample + done);  // the sample index of the RNG stream
        pc.sampleCount = uint32_t(count);
        const uint32_t total = uint32_t(pixels * uint64_t(count));
        // Slots this batch uses: no more than it has samples (the no-compaction variant
        // runs every kernel over all of them).
        const uint32_t slots = std::min(pool, total);
        stages.slotGroups = Groups(slots, gpu::kWfGroupSize);
        gpu::GpuWfControl init{};
        init.queue = glm::uvec4(0u, 0u, compacted ? slots : 0u, slots);
        init.samples = glm::uvec4(0u, total, 0u, 0u);
        // All paths fit at once: they all start in the first iteration and end within
        // maxDepth + 1, so the batch is one submit, accumulation included.
        const bool oneWave = total <= slots;
        uint32_t iteration = 0;
        gpu::GpuWfControl c{};
        for (bool finished = false; !finished;) {
            // The rest of the batch may take up to maxDepth + 1 iterations per path started.
            const uint32_t iterations =
                std::min(iteration == 0 ? firstIterations + (oneWave ? 0 : Groups(total, pool) - 1)
                                        : firstIterations,
                         maxIterations);
            ctx_.Submit([&](VkCommandBuffer cmd) {
                if (iteration == 0)
                    frame.Reset(cmd, init, compacted, slots);
                FullBarrier(cmd);
                batchTimer.Begin(cmd);
                timer.Begin(cmd);
                for (uint32_t k = 0; k < iterations; ++k) {
                    stages.Iteration(cmd, iteration + k,
                                     [&] { capture.Record(cmd, frame, iteration + k); });
                }
                if (oneWave)
                    stages.Accumulate(cmd, s.width, s.height);
                batchTimer.End(cmd);
                const VkBufferCopy region{.size = sizeof(gpu::GpuWfControl)};
                vkCmdCopyBuffer(cmd, frame.control.Handle(), frame.controlHost.Handle(), 1,
                                &region);
            });
            iteration += iterations;
            work.slotIterations += uint64_t(slots) * iterations;
            timer.Collect(stageSeconds);
            if (batchTimer.Supported())
                local.gpuSeconds += batchTimer.Seconds();
            frame.controlHost.Invalidate();
            std::memcpy(&c, frame.controlHost.Mapped(), sizeof(c));
            // Survivors of the last iteration are in the queue the next one would read.
            finished = c.samples.x >= c.samples.y && c.queue[iteration & 1u] == 0;
            if (oneWave && !finished) {
                throw std::logic_error(
                    "wavefront: paths still alive after maxDepth + 1 iterations");
            }
        }
        ctx_.Submit([&](VkCommandBuffer cmd) {
            batchTimer.Begin(cmd);
            timer.Begin(cmd);
            if (!oneWave)
                stages.Accumulate(cmd, s.width, s.height);
            batchTimer.End(cmd);
            const VkBufferCopy region{.size = sizeof(gpu::GpuCounters)};
            vkCmdCopyBuffer(cmd, frame.counters.Handle(), frame.countersHost.Handle(), 1, &region);
        });
        if (!oneWave) {
            timer.Collect(stageSeconds);
            if (batchTimer.Supported())
                local.gpuSeconds += batchTimer.Seconds();
        }
        frame.countersHost.Invalidate();
        gpu::GpuCounters counts;
        std::memcpy(&counts, frame.countersHost.Mapped(), sizeof(counts));
        // The kernels count their rays in the control block's spread counters.
        for (uint32_t r : c.rays)
            counts.rays += r;
        AddBatchCounters(counts, local);
        for (uint32_t i = 0; i < gpu::kWfTrackedIterations; ++i) {
            local.pathsPerIteration[i] += c.alive[i];
            work.extended += c.alive[i];
        }
        for (uint32_t b = 0; b < gpu::kWfSortBins; ++b)
            binTotals_[b] += uint64_t(c.sortTotal[b]) + c.sortCount[b];
        capture.Collect(pool);
        work.samples += total;
        work.pixelBatches += pixels;
    };
    const int64_t done = RunBatchLoop(ctx_, s, maxBatch, progress, stop, frame.sum, frame.sumSq,
                                      checkpoint, local, runBatch);
    while (!local.pathsPerIteration.empty() && local.pathsPerIteration.back() == 0) {
        local.pathsPerIteration.pop_back();
    }
    const std::array<double, kStages> bytes =
        WavefrontStageBytes({.compaction = compaction,
                             .sorted = sorted,
                             .meshes = kernels_.HasMeshes(),
                             .motionBlur = kernels_.HasMotionBlur()},
                            work);
    for (int i = 0; i < kStages; ++i) {
        local.stageSeconds.emplace_back(kStageNames[i], stageSeconds[i]);
        local.stageBytes.emplace_back(kStageNames[i], bytes[i]);
    }
    if (stats)
        *stats = local;
    return DownloadFilmSums(ctx_, frame.sum, frame.sumSq, s.width, s.height, done);
}

FilmSums WavefrontRenderer::Render(const RenderSettings& s, const CameraBasis& camera,
                                   const ProgressFn& progress, const std::atomic<bool>* stop,
                                   RenderStats* stats) {
    // The CLI refuses --adaptive here (WavefrontSupport); a library caller is told, not ignored.
    if (s.adaptive) {
        throw std::invalid_argument(
            "adaptive sampling is the megakernel's: the wavefront's queues have no per-pixel "
            "sample end");
    }
    // As the megakernel: a lost device or exhausted memory mid-render returns the last host
    // checkpoint of the film, as an interrupted render returns what it has.
    FilmCheckpoint checkpoint;
    try {
        return RenderBatches(s, camera, progress, stop, stats, checkpoint);
    } catch (const vk::DeviceFault& fault) {
        return checkpoint.Recover(fault, stats);  // rethrows when nothing was accumulated yet
    }
}

}  // namespace aperture
