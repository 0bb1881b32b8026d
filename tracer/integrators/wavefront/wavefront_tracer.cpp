#include "tracer/integrators/wavefront/wavefront_tracer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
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
#include "tracer/integrators/wavefront/wf_types.h"
#include "tracer/render/baked_kernel.h"
#include "tracer/render/batching.h"
#include "tracer/render/film.h"
#include "tracer/render/film_checkpoint.h"
#include "tracer/render/push_constants.h"
#include "tracer/render/stage_timer.h"
#include "tracer/vk/gpu_timer.h"
#include "tracer/vk/vk_check.h"

namespace aperture {

namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
// Samples whose radiance one batch keeps (16 bytes each): 64 MiB.
constexpr uint64_t kMaxBatchSamples = uint64_t(1) << 22;
constexpr uint32_t kDefaultPathSlots = uint32_t(1) << 20;

enum Stage { kGenerate, kExtend, kSort, kShade, kCompact, kAccumulate, kStages };
static_assert(WavefrontTracer::kStageNames.size() == kStages);
static_assert(WavefrontTracer::kSortBins == gpu::kWfSortBins);

template <size_t N>
std::span<const uint32_t> Spirv(const uint32_t (&code)[N]) {
    return {code, N};
}

// Every write so far is visible to every later read: shader, transfer and indirect
// arguments alike. Between all stages: they are few and each depends on the last.
void FullBarrier(VkCommandBuffer cmd) {
    const VkMemoryBarrier barrier{
        .sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
        .srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT,
        .dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                         VK_ACCESS_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                         VK_ACCESS_TRANSFER_WRITE_BIT,
    };
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT |
                             VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         0, 1, &barrier, 0, nullptr, 0, nullptr);
}

uint32_t Groups(uint64_t n, uint32_t size) {
    return uint32_t((n + size - 1) / size);
}

}  // namespace

bool ParseCompaction(const std::string& name, uint32_t* compaction) {
    for (uint32_t c = 0; c < gpu::kCompactionCount; ++c) {
        if (name == CompactionName(c)) {
            *compaction = c;
            return true;
        }
    }
    return false;
}

bool ParseMaterialSort(const std::string& name, uint32_t* sort) {
    for (uint32_t m = 0; m < gpu::kMaterialSortCount; ++m) {
        if (name == MaterialSortName(m)) {
            *sort = m;
            return true;
        }
    }
    return false;
}

const char* MaterialSortName(uint32_t sort) {
    switch (sort) {
        case gpu::kMaterialSortOff:
            return "off";
        case gpu::kMaterialSortBin:
            return "bin";
        default:
            return "?";
    }
}

const char* MaterialBinName(uint32_t bin) {
    static const char* const names[gpu::kWfSortBins] = {"miss",  "emitter", "medium", "diffuse",
                                                        "phong", "mirror",  "glass",  "mixed"};
    return bin < gpu::kWfSortBins ? names[bin] : "?";
}

const char* CompactionName(uint32_t compaction) {
    switch (compaction) {
        case gpu::kCompactionNone:
            return "none";
        case gpu::kCompactionAtomic:
            return "atomic";
        case gpu::kCompactionSubgroup:
            return "subgroup";
        case gpu::kCompactionScan:
            return "scan";
        default:
            return "?";
    }
}

std::string DescribeWavefrontStats(const RenderSettings& settings, const RenderStats& stats) {
    std::string line = "wavefront, ";
    line += CompactionName(settings.compaction);
    line += " compaction: ";
    char buf[96];
    if (stats.gpuSeconds <= 0.0) {
        line += "no GPU timestamps";
    } else {
        std::snprintf(buf, sizeof buf, "GPU %.3f s", stats.gpuSeconds);
        line += buf;
        for (const auto& [name, seconds] : stats.stageSeconds) {
            if (name == std::string("sort") && seconds == 0.0)
                continue;  // no material sort
            std::snprintf(buf, sizeof buf, ", %s %.1f%%", name.c_str(),
                          100.0 * seconds / stats.gpuSeconds);
            line += buf;
        }
    }
    line += "; paths per iteration:";
    for (size_t i = 0; i < std::min<size_t>(stats.pathsPerIteration.size(), 12); ++i) {
        line += ' ';
        line += std::to_string(stats.pathsPerIteration[i]);
    }
    if (stats.pathsPerIteration.size() > 12)
        line += " ...";
    return line;
}

std::string DescribeBinTotals(const std::array<uint64_t, 8>& totals) {
    uint64_t all = 0;
    for (uint64_t t : totals)
        all += t;
    std::string line = "material sort: path vertices per bin:";
    char buf[64];
    for (uint32_t b = 0; b < totals.size(); ++b) {
        if (totals[b] == 0)
            continue;
        std::snprintf(buf, sizeof buf, " %s %.1f%%", MaterialBinName(b),
                      100.0 * double(totals[b]) / double(all));
        line += buf;
    }
    return line;
}

// The kernels of one PipelineKey: the variant's build, a compaction and a material sort.
struct WavefrontTracer::Pipelines {
    std::unique_ptr<vk::ComputePipeline> setup, generate, extend, shade, compact, accumulate;
    std::unique_ptr<vk::ComputePipeline> scan[3];  // scan compaction only
    std::unique_ptr<vk::ComputePipeline> sort;     // material sort only

    std::vector<vk::ComputePipeline*> All() {
        std::vector<vk::ComputePipeline*> all = {setup.get(), generate.get(), extend.get(),
                                                 shade.get(), accumulate.get()};
        if (compact)
            all.push_back(compact.get());
        if (sort)
            all.push_back(sort.get());
        for (auto& s : scan) {
            if (s)
                all.push_back(s.get());
        }
        return all;
    }
};

WavefrontTracer::WavefrontTracer(vk::Context& ctx, const GpuSceneData& scene)
    : ctx_(ctx),
      origin_(scene.origin),
      kernels_(scene),
      shapeCount_(uint32_t(scene.shapes.size())),
      emitterCount_(uint32_t(scene.emitters.size())),
      buffers_(ctx, scene) {}

WavefrontTracer::~WavefrontTracer() = default;

void WavefrontTracer::SetMaterialSort(uint32_t sort) {
    if (sort >= gpu::kMaterialSortCount) {
        throw std::invalid_argument("unknown material sort " + std::to_string(sort));
    }
    materialSort_ = sort;
}

KernelVariant WavefrontTracer::VariantFor(const RenderSettings& s,
                                          const CameraBasis& camera) const {
    KernelVariant v = kernels_.VariantFor(s.kernel, s.geometry, false, camera, ctx_.Limits(),
                                          s.sampler, s.lightSampling);
    v.workgroupCounters = WorkgroupCountersPay(ctx_.Info().type);
    return v;
}

WavefrontTracer::Pipelines& WavefrontTracer::PipelinesFor(const PipelineKey& key) {
    const uint32_t compaction = key.compaction, sort = key.sort;
    if (compaction >= gpu::kCompactionCount) {
        throw std::invalid_argument("unknown compaction variant " + std::to_string(compaction));
    }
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
    const bool selects = RecordSelectsPay(ctx_.Info().type);
    const std::vector<uint32_t> extend =
        baked ? kernels_.BakedSpirv(shaders::kWavefrontGlslSources, "wf_extend.comp", selects)
              : std::vector<uint32_t>{};
    const std::vector<uint32_t> shade =
        baked ? kernels_.BakedSpirv(shaders::kWavefrontGlslSources, "wf_shade.comp", selects)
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

FilmSums WavefrontTracer::RenderBatches(const RenderSettings& s, const CameraBasis& camera,
                                        const ProgressFn& progress, const std::atomic<bool>* stop,
                                        RenderStats* stats, FilmCheckpoint& checkpoint) {
    Pipelines& pipes = PipelinesFor(
        {.variant = VariantFor(s, camera), .compaction = s.compaction, .sort = materialSort_});
    const bool compacted = s.compaction != gpu::kCompactionNone;
    const bool sorted = materialSort_ != gpu::kMaterialSortOff;
    binTotals_.fill(0);
    const uint64_t pixels = uint64_t(s.width) * uint64_t(s.height);
    // Samples of one batch: their radiance is kept until accumulate; the 32-bit ray counter
    // must not wrap (at most 2 rays per bounce plus the camera ray per sample).
    const int64_t maxBatch = std::clamp<int64_t>(
        std::min(int64_t(kMaxBatchSamples / pixels), MaxBatchForRayCounter(pixels, s.maxDepth)), 1,
        std::max<int64_t>(s.spp, 1));
    const uint64_t maxSamples = pixels * uint64_t(maxBatch);
    const uint32_t pool = uint32_t(std::min<uint64_t>(
        s.wavefrontPaths > 0 ? s.wavefrontPaths : kDefaultPathSlots, maxSamples));

    const VkBufferUsageFlags rw =
        kStorage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    auto device = [&](VkDeviceSize bytes, VkBufferUsageFlags extra = 0) {
        return vk::Buffer(ctx_, std::max<VkDeviceSize>(bytes, 16), rw | extra,
                          vk::MemoryKind::Device);
    };
    const VkDeviceSize filmBytes = pixels * sizeof(glm::vec4);
    vk::Buffer sum = device(filmBytes), sumSq = device(filmBytes);
    vk::Buffer counters = device(sizeof(gpu::GpuCounters));
    vk::Buffer origin = device(VkDeviceSize(pool) * 16),
               direction = device(VkDeviceSize(pool) * 16);
    vk::Buffer throughput = device(VkDeviceSize(pool) * 16), info = device(VkDeviceSize(pool) * 16);
    vk::Buffer bary = device(VkDeviceSize(pool) * 8), prevPoint = device(VkDeviceSize(pool) * 16);
    vk::Buffer flags = device(VkDeviceSize(pool) * 4);
    vk::Buffer queues = device(VkDeviceSize(pool) * 8), freeSlots = device(VkDeviceSize(pool) * 4);
    vk::Buffer control = device(sizeof(gpu::GpuWfControl), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    vk::Buffer samples = device(maxSamples * sizeof(glm::vec4));
    vk::Buffer blockSums = device(VkDeviceSize(Groups(pool, gpu::kWfScanGroupSize)) * 4);
    vk::Buffer sortKeys = device(sorted ? VkDeviceSize(pool) * 4 : 0);
    vk::Buffer sortedQueue = device(sorted ? VkDeviceSize(pool) * 4 : 0);
    // The test hook's copies of the queues, the bins and the control block.
    SortCapture* capture = sorted ? capture_ : nullptr;
    capture_ = nullptr;
    std::unique_ptr<vk::Buffer> captureHost;
    const VkDeviceSize captureQueues = VkDeviceSize(pool) * 8, captureControl = 3 * captureQueues;
    if (capture) {
        *capture = SortCapture{.iteration = capture->iteration};
        captureHost = std::make_unique<vk::Buffer>(ctx_, captureControl + sizeof(gpu::GpuWfControl),
                                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                   vk::MemoryKind::Readback);
    }
    std::vector<uint32_t> identity(pool);
    std::iota(identity.begin(), identity.end(), 0u);
    vk::Buffer allSlots = vk::CreateDeviceBuffer(ctx_, identity.data(), identity.size() * 4,
                                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    vk::Buffer countersHost(ctx_, sizeof(gpu::GpuCounters), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            vk::MemoryKind::Readback);
    vk::Buffer controlHost(ctx_, sizeof(gpu::GpuWfControl), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           vk::MemoryKind::Readback);

    const auto scene = buffers_.Bindings(sum.Handle(), sumSq.Handle(), counters.Handle());
    VkBuffer bindings[gpu::kWfBindingCount];
    std::copy(scene.begin(), scene.end(), bindings);
    static_assert(std::tuple_size_v<decltype(scene)> == gpu::kWfBindingFirst);
    const vk::Buffer* wavefront[] = {&origin,    &direction, &throughput, &info,       &bary,
                                     &prevPoint, &flags,     &queues,     &freeSlots,  &control,
                                     &samples,   &blockSums, &sortKeys,   &sortedQueue};
    static_assert(std::size(wavefront) == gpu::kWfBindingCount - gpu::kWfBindingFirst);
    for (size_t b = 0; b < std::size(wavefront); ++b)
        bindings[gpu::kWfBindingFirst + b] = wavefront[b]->Handle();
    for (vk::ComputePipeline* p : pipes.All())
        p->BindBuffers(bindings);
    ctx_.Submit([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, sum.Handle(), 0, VK_WHOLE_SIZE, 0);
        vkCmdFillBuffer(cmd, sumSq.Handle(), 0, VK_WHOLE_SIZE, 0);
    });

    gpu::GpuPushConstants pc = RenderPushConstants(camera, s, origin_, shapeCount_, emitterCount_);

    // Indirect dispatches: ComputePipeline::Dispatch with no workgroups binds the pipeline,
    // its descriptor set and the push constants; the indirect dispatch then uses them.
    auto indirect = [&](VkCommandBuffer cmd, const vk::ComputePipeline& p, VkDeviceSize offset) {
        p.Dispatch(cmd, &pc, 0, 0);
        vkCmdDispatchIndirect(cmd, control.Handle(), offset);
    };
    uint32_t slotGroups = Groups(pool, gpu::kWfGroupSize);  // per batch, below
    const VkDeviceSize generateArgs = offsetof(gpu::GpuWfControl, generateArgs);
    const VkDeviceSize pathArgs = offsetof(gpu::GpuWfControl, pathArgs);
    const VkDeviceSize scanArgs = offsetof(gpu::GpuWfControl, scanArgs);
    bool captureFirstBatch = capture != nullptr;
    auto recordIteration = [&](VkCommandBuffer cmd, StageTimer& timer, uint32_t iteration) {
        pc.mode.z =
            (pc.mode.z & ~gpu::kWfQueueBit) | ((iteration & 1u) != 0u ? gpu::kWfQueueBit : 0u);
        pipes.setup->Dispatch(cmd, &pc, 1, 1);
        FullBarrier(cmd);
        if (compacted) {
            indirect(cmd, *pipes.generate, generateArgs);
        } else {
            pipes.generate->Dispatch(cmd, &pc, slotGroups, 1);
        }
        FullBarrier(cmd);
        timer.Mark(cmd, kGenerate);
        if (compacted) {
            indirect(cmd, *pipes.extend, pathArgs);
        } else {
            pipes.extend->Dispatch(cmd, &pc, slotGroups, 1);
        }
        FullBarrier(cmd);
        timer.Mark(cmd, kExtend);
        if (sorted) {
            indirect(cmd, *pipes.sort, pathArgs);
            FullBarrier(cmd);
            timer.Mark(cmd, kSort);
            if (captureFirstBatch && iteration == capture->iteration) {
                const VkBufferCopy q{.size = captureQueues},
                    k{.dstOffset = captureQueues, .size = captureQueues / 2};
                const VkBufferCopy o{.dstOffset = captureQueues + captureQueues / 2,
                                     .size = captureQueues / 2};
                const VkBufferCopy c{.dstOffset = captureControl,
                                     .size = sizeof(gpu::GpuWfControl)};
                vkCmdCopyBuffer(cmd, queues.Handle(), captureHost->Handle(), 1, &q);
                vkCmdCopyBuffer(cmd, sortKeys.Handle(), captureHost->Handle(), 1, &k);
                vkCmdCopyBuffer(cmd, sortedQueue.Handle(), captureHost->Handle(), 1, &o);
                vkCmdCopyBuffer(cmd, control.Handle(), captureHost->Handle(), 1, &c);
                FullBarrier(cmd);
                capture->captured = true;
            }
        }
        if (compacted) {
            indirect(cmd, *pipes.shade, pathArgs);
        } else {
            pipes.shade->Dispatch(cmd, &pc, slotGroups, 1);
        }
        FullBarrier(cmd);
        timer.Mark(cmd, kShade);
        if (s.compaction == gpu::kCompactionScan) {
            indirect(cmd, *pipes.scan[0], scanArgs);
            FullBarrier(cmd);
            pipes.scan[1]->Dispatch(cmd, &pc, 1, 1);
            FullBarrier(cmd);
            indirect(cmd, *pipes.scan[2], scanArgs);
        } else if (compacted) {
            indirect(cmd, *pipes.compact, pathArgs);
        } else {
            pipes.compact->Dispatch(cmd, &pc, slotGroups, 1);
        }
        FullBarrier(cmd);
        timer.Mark(cmd, kCompact);
    };

    RenderStats local;
    local.pathLengthHistogram.assign(gpu::kPathLengthBins, 0);
    local.pathsPerIteration.assign(gpu::kWfTrackedIterations, 0);
    double stageSeconds[kStages] = {};
    const uint32_t firstIterations = s.maxDepth + 1;  // every path ends within maxDepth + 1
    StageTimer timer(ctx_, 8 + 4 * 64 + 16 * std::max<uint32_t>(firstIterations, 64), kStages);
    vk::GpuTimer batchTimer(ctx_);
    int64_t done = 0;
    int64_t batch = 1;
    const double start = NowSeconds();
    while (done < s.spp && !(stop && stop->load())) {
        int64_t count = BatchWithinTimeLimit(std::min(batch, s.spp - done), done,
                                             NowSeconds() - start, s.timeLimit);
        if (count == 0)
            break;
        count = std::min(count, maxBatch);
        pc.image.z = uint32_t(s.firstSample + done);  // the sample index of the RNG stream
        pc.image.w = uint32_t(count);
        const uint32_t total = uint32_t(pixels * uint64_t(count));
        // Slots this batch uses: no more than it has samples (the no-compaction variant
        // runs every kernel over all of them).
        const uint32_t slots = std::min(pool, total);
        slotGroups = Groups(slots, gpu::kWfGroupSize);
        gpu::GpuWfControl init{};
        init.queue = glm::uvec4(0u, 0u, compacted ? slots : 0u, slots);
        init.samples = glm::uvec4(0u, total, 0u, 0u);
        // All paths fit at once: they all start in the first iteration and end within
        // maxDepth + 1, so the batch is one submit, accumulation included.
        const bool oneWave = total <= slots;
        const double t0 = NowSeconds();
        uint32_t iteration = 0;
        bool finished = false;
        gpu::GpuWfControl c{};
        for (int submit = 0; !finished; ++submit) {
            // The rest of the batch may take up to maxDepth + 1 iterations per path started.
            const uint32_t iterations = std::min<uint32_t>(
                submit == 0 ? firstIterations + (oneWave ? 0 : Groups(total, pool) - 1)
                            : firstIterations,
                std::max<uint32_t>(firstIterations, 64));
            ctx_.Submit([&](VkCommandBuffer cmd) {
                if (submit == 0) {
                    vkCmdFillBuffer(cmd, counters.Handle(), 0, VK_WHOLE_SIZE, 0);
                    vkCmdUpdateBuffer(cmd, control.Handle(), 0, sizeof(init), &init);
                    if (compacted) {
                        const VkBufferCopy all{.size = VkDeviceSize(slots) * 4};
                        vkCmdCopyBuffer(cmd, allSlots.Handle(), freeSlots.Handle(), 1, &all);
                    } else {
                        vkCmdFillBuffer(cmd, flags.Handle(), 0, VK_WHOLE_SIZE, 0);
                    }
                }
                FullBarrier(cmd);
                batchTimer.Begin(cmd);
                timer.Begin(cmd);
                for (uint32_t k = 0; k < iterations; ++k)
                    recordIteration(cmd, timer, iteration + k);
                if (oneWave) {
                    pipes.accumulate->Dispatch(cmd, &pc,
                                               Groups(uint32_t(s.width), gpu::kWorkgroupSize),
                                               Groups(uint32_t(s.height), gpu::kWorkgroupSize));
                    FullBarrier(cmd);
                    timer.Mark(cmd, kAccumulate);
                }
                batchTimer.End(cmd);
                const VkBufferCopy region{.size = sizeof(gpu::GpuWfControl)};
                vkCmdCopyBuffer(cmd, control.Handle(), controlHost.Handle(), 1, &region);
            });
            iteration += iterations;
            timer.Collect(stageSeconds);
            if (batchTimer.Supported())
                local.gpuSeconds += batchTimer.Seconds();
            controlHost.Invalidate();
            std::memcpy(&c, controlHost.Mapped(), sizeof(c));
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
            if (!oneWave) {
                pipes.accumulate->Dispatch(cmd, &pc, Groups(uint32_t(s.width), gpu::kWorkgroupSize),
                                           Groups(uint32_t(s.height), gpu::kWorkgroupSize));
                FullBarrier(cmd);
                timer.Mark(cmd, kAccumulate);
            }
            batchTimer.End(cmd);
            const VkBufferCopy region{.size = sizeof(gpu::GpuCounters)};
            vkCmdCopyBuffer(cmd, counters.Handle(), countersHost.Handle(), 1, &region);
        });
        if (!oneWave) {
            timer.Collect(stageSeconds);
            if (batchTimer.Supported())
                local.gpuSeconds += batchTimer.Seconds();
        }
        const double batchSeconds = NowSeconds() - t0;
        countersHost.Invalidate();
        gpu::GpuCounters counts;
        std::memcpy(&counts, countersHost.Mapped(), sizeof(counts));
        AddBatchCounters(counts, local);
        for (uint32_t i = 0; i < gpu::kWfTrackedIterations; ++i)
            local.pathsPerIteration[i] += c.alive[i];
        for (uint32_t b = 0; b < gpu::kWfSortBins; ++b)
            binTotals_[b] += uint64_t(c.sortTotal[b]) + c.sortCount[b];
        if (captureFirstBatch) {
            captureFirstBatch = false;
            if (capture->captured) {
                captureHost->Invalidate();
                const auto* bytes = static_cast<const uint8_t*>(captureHost->Mapped());
                gpu::GpuWfControl cc;
                std::memcpy(&cc, bytes + captureControl, sizeof(cc));
                // The kernels' pool size is the batch's slots (queue.w), which may be below pool.
                const uint32_t cur = capture->iteration & 1u, length = cc.queue[cur],
                               stride = cc.queue.w;
                const auto* words = reinterpret_cast<const uint32_t*>(bytes);
                capture->queue.assign(words + size_t(cur) * stride,
                                      words + size_t(cur) * stride + length);
                capture->keys.assign(words + 2 * size_t(pool), words + 2 * size_t(pool) + length);
                capture->sorted.assign(words + 3 * size_t(pool), words + 3 * size_t(pool) + length);
                std::copy(std::begin(cc.sortCount), std::end(cc.sortCount),
                          capture->counts.begin());
            }
        }
        done += count;
        if (progress)
            progress(done, NowSeconds() - start);
        batch = NextBatchSize(s.targetBatchSeconds, batchSeconds, count, maxBatch);
        checkpoint.AfterBatch(ctx_, sum, sumSq, s, done, local, NowSeconds() - start);
    }
    local.seconds = NowSeconds() - start - checkpoint.CopySeconds();
    while (!local.pathsPerIteration.empty() && local.pathsPerIteration.back() == 0) {
        local.pathsPerIteration.pop_back();
    }
    for (int i = 0; i < kStages; ++i)
        local.stageSeconds.emplace_back(kStageNames[i], stageSeconds[i]);

    if (stats)
        *stats = local;
    return DownloadFilmSums(ctx_, sum, sumSq, s.width, s.height, done);
}

FilmSums WavefrontTracer::Render(const RenderSettings& s, const CameraBasis& camera,
                                 const ProgressFn& progress, const std::atomic<bool>* stop,
                                 RenderStats* stats) {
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
