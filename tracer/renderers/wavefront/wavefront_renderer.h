// The wavefront renderer: the megakernel's estimator split into kernels that each
// run over a queue of paths: setup (queue sizes and indirect dispatch arguments, on the GPU),
// generate (camera paths into free slots, regenerating finished ones until the batch's
// samples are all started), extend (nearest hit), shade (the megakernel's path vertex,
// shaders/lib/path_vertex.glsl: emission with MIS, next-event estimation with an inline
// shadow ray, BSDF sampling, Russian roulette, media), compact (four variants,
// RenderSettings::compaction) and, once per batch, accumulate (per-sample radiance into the
// film sums in sample order, so the sums have the megakernel's shape and do not depend on
// the order paths finish in). Path state is structure-of-arrays in storage buffers
// (kBytesPerPath). The kernels are built as the megakernel is (KernelSpecialization): the
// same --kernel (generic, specialized, baked) and --geometry variants, motion blur included;
// only the megakernel's path regeneration has no meaning here.
// Optionally (RenderSettings::materialSort) the queue is sorted by material class between extend
// and shade, a counting sort on the GPU: extend counts the bins, one more kernel scatters.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tracer/kernels/kernel_specialization.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/render/batching.h"
#include "tracer/render/film_sums.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/render_stats.h"
#include "tracer/render/renderer.h"
#include "tracer/render/scene_buffers.h"
#include "tracer/renderers/wavefront/wavefront_choices.h"
#include "tracer/scene/camera.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/compute_pipeline.h"
#include "tracer/vk/context.h"

namespace aperture {

class FilmCheckpoint;

/// A name of kCompactionChoices to gpu::kCompaction*; false for an unknown name.
bool ParseCompaction(const std::string& name, uint32_t* compaction);
const char* CompactionName(uint32_t compaction);

/// The compaction a render gets without --compaction: scan on GPUs, subgroup on CPU devices.
uint32_t DefaultCompaction(VkPhysicalDeviceType device);
/// Path slots without --path-slots: 2^22 on GPUs, 2^20 on CPU devices (at most a batch's
/// samples either way).
uint32_t DefaultPathSlots(VkPhysicalDeviceType device);

/// A name of kMaterialSortChoices to gpu::kMaterialSort*; false for an unknown name.
bool ParseMaterialSort(const std::string& name, uint32_t* sort);
const char* MaterialSortName(uint32_t sort);
/// Name of material-sort bin gpu::kWfBin* ("miss", "emitter", "medium", "diffuse", ...).
const char* MaterialBinName(uint32_t bin);

/// One line for the log: GPU time, each stage's share of it (compaction's among them) and
/// the paths in flight of the first iterations.
std::string DescribeWavefrontStats(uint32_t compaction, const RenderStats& stats);

/// One line for the log: the share of shaded path vertices per material-sort bin.
std::string DescribeBinTotals(const std::array<uint64_t, 8>& totals);

/// What the wavefront honours (its line in the options table's support check).
RendererSupport WavefrontSupport();

class WavefrontRenderer final : public Renderer {
public:
    /// Path state per slot (origin, direction, throughput, info, barycentrics) plus flag,
    /// two queue entries and a free-list entry.
    static constexpr uint32_t kStateBytesPerPath = 88;
    static constexpr uint32_t kBytesPerPath = kStateBytesPerPath + 16;
    /// With the material sort: a bin and a sorted-queue entry per slot on top.
    static constexpr uint32_t kSortBytesPerPath = 8;
    static constexpr uint32_t kSortBins = 8;  // gpu::kWfSortBins
    /// Stage names, in the order of RenderStats::stageSeconds ("sort": the scatter kernel
    /// of the material sort, 0 without it; its counting runs inside extend).
    static constexpr std::array<const char*, 6> kStageNames = {"generate", "extend",  "sort",
                                                               "shade",    "compact", "accumulate"};

    /// A test hook: the queues as the sort of one iteration of the first batch left them.
    struct SortCapture {
        uint32_t iteration = 0;                    // which iteration to capture (0 = the first)
        bool captured = false;                     // false if the first batch ended before it
        std::vector<uint32_t> queue;               // the current queue's slots, in queue order
        std::vector<uint32_t> keys;                // the bin of each queue entry (extend)
        std::vector<uint32_t> sorted;              // the sorted queue shade reads
        std::array<uint32_t, kSortBins> counts{};  // paths per bin (extend's counts)
    };

    WavefrontRenderer(vk::Context& ctx, const GpuSceneData& scene);
    ~WavefrontRenderer() override;

    RendererKind Kind() const override { return RendererKind::Wavefront; }
    RendererSupport Support() const override { return WavefrontSupport(); }

    /// The build of the kernels Render uses for these settings and this camera (as
    /// MegakernelRenderer::VariantFor, without path regeneration). Throws std::runtime_error when
    /// settings.kernel is Baked and the scene cannot be baked.
    KernelVariant VariantFor(const RenderSettings& settings, const CameraBasis& camera) const;
    /// Bakes kernels with `choices` instead of BakeChoicesFor this device (as
    /// MegakernelRenderer::SetBakeChoices: another kind of device's choices, on this one).
    void SetBakeChoices(const BakeChoices& choices) { bakeChoices_ = choices; }
    /// settings.compaction, else DefaultCompaction of this device.
    uint32_t CompactionFor(const RenderSettings& settings) const;

    /// Renderer::Render; also fills stats->stageSeconds, gpuSeconds and pathsPerIteration.
    /// Throws std::invalid_argument for an unknown compaction or material sort, or for
    /// settings.materialSort with kCompactionNone (no queue to sort).
    FilmSums Render(const RenderSettings& settings, const CameraBasis& camera,
                    const ProgressFn& progress, const std::atomic<bool>* stop,
                    RenderStats* stats) override;
    RenderReport Report(const RenderSettings& settings, const CameraBasis& camera,
                        const RenderStats& stats) const override;

    /// Path vertices shaded per bin (gpu::kWfBin*) in the last Render; zeros without the sort.
    const std::array<uint64_t, kSortBins>& BinTotals() const { return binTotals_; }
    /// Test hook: the next Render fills *capture (until then it must stay alive); null: off.
    void CaptureSort(SortCapture* capture) { capture_ = capture; }

private:
    struct Pipelines;
    struct Frame;        // the buffers of one render
    struct Stages;       // what one iteration records, a function a stage
    struct CaptureCopy;  // the sort capture's copies
    struct PipelineKey {
        KernelVariant variant;
        uint32_t compaction = 0;
        uint32_t sort = 0;
        bool operator==(const PipelineKey&) const = default;
    };
    Pipelines& PipelinesFor(const PipelineKey& key);
    // Render's batch loop; Render keeps the checkpoint it returns on a device fault.
    FilmSums RenderBatches(const RenderSettings& settings, const CameraBasis& camera,
                           const ProgressFn& progress, const std::atomic<bool>* stop,
                           RenderStats* stats, FilmCheckpoint& checkpoint);

    /// Samples one batch may keep the radiance of (16 bytes each), by device.
    uint64_t MaxBatchSamples() const;

    vk::Context& ctx_;
    glm::dvec3 origin_;
    KernelSpecialization kernels_;
    uint32_t shapeCount_;
    uint32_t emitterCount_;
    SceneBuffers buffers_;
    // By variant, compaction and material sort, made on first use.
    std::vector<std::pair<PipelineKey, std::unique_ptr<Pipelines>>> pipelines_;
    std::array<uint64_t, kSortBins> binTotals_{};
    SortCapture* capture_ = nullptr;
    std::optional<BakeChoices> bakeChoices_;  // SetBakeChoices
};

}  // namespace aperture
