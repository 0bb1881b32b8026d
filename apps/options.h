// Command-line options of `aperture render` (and the render options `aperture view` shares):
// typed fields, filled from one table (render_options.cpp) that also writes the usage text and
// checks every combination before any work starts.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "apps/option_table.h"
#include "shaders/shared/gpu_types.h"
#include "tracer/kernels/geometry_placement.h"
#include "tracer/kernels/kernel_features.h"
#include "tracer/render/renderer.h"
#include "tracer/renderers/wavefront/wavefront_choices.h"

namespace aperture {

struct RenderOptions {
    std::string scene;
    std::vector<std::string> outputs;    // -o, repeatable; empty = named after the scene file
    bool sceneOutput = false;            // --scene-output: without -o, the scene's FILE
    std::optional<int64_t> spp;          // default: the scene's ITERATIONS
    double timeLimit = 0.0;              // seconds, 0 = none
    std::optional<double> batchSeconds;  // --batch-seconds: RenderSettings::targetBatchSeconds
    uint32_t seed = 0;
    std::optional<int> width, height;            // --res WxH
    std::optional<uint32_t> maxDepth;            // unset: the scene's DEPTH, else kDefaultMaxDepth
    uint32_t integrator = gpu::kIntegratorPath;  // kIntegratorChoices
    RendererKind renderer = RendererKind::Megakernel;  // kRendererChoices
    std::optional<uint32_t> compaction;                // unset: DefaultCompaction of the device
    uint32_t materialSort = gpu::kMaterialSortOff;
    uint32_t pathSlots = 0;  // 0 = DefaultPathSlots of the device
    KernelChoice kernel = KernelChoice::Auto;
    std::optional<GeometryPlacement> geometry;  // unset: auto (AutoPlacement)
    RegenerateChoice regenerate = RegenerateChoice::Auto;
    uint32_t sampler = gpu::kSamplerIndependent;
    std::optional<uint32_t> lightSampling;  // unset: DefaultLightSampling of the device
    bool adaptive = false;                  // --adaptive: RenderSettings::adaptive
    std::optional<int> frame;               // --frame N; default: every camera frame
    bool motionBlur = false;                // --motion-blur: shutter from frame N to N + 1
    std::string device;                     // --device INDEX|NAME (or APERTURE_DEVICE)
    std::string devices;         // --devices all|LIST: several devices (device_scheduler.h)
    bool deterministic = false;  // --deterministic: with --devices, a fixed chunk grid
    int64_t chunkSpp = 0;        // --chunk-spp N: that grid's chunk; 0 = spp / 32
    std::string stats;           // --stats FILE.json
    bool strict = false;
    std::string edition;  // --edition: the scene format's edition; empty = detected
    bool validate = false;
    bool quiet = false;
    bool dryRun = false;  // --dry-run: check scene and flags, render nothing
};

/// Scattering events per path without --max-depth or a scene DEPTH.
inline constexpr uint32_t kDefaultMaxDepth = 8;

/// Every option of `aperture render`, bound to `target`: the one table that parses them,
/// documents them and knows which renderer supports which.
std::vector<Option> RenderOptionTable(RenderOptions& target);

/// Parses the arguments after "render" and checks their combinations. Throws UsageError.
RenderOptions ParseRenderOptions(const std::vector<std::string>& args);

/// Checks `o` against what its renderer supports and the options that exclude each other
/// (the table's rules); ParseRenderOptions calls it. Throws UsageError naming both flags.
void CheckRenderOptions(const RenderOptions& o);

/// `aperture render --help`, from the table.
std::string RenderUsage();

/// The flag that selects `kind`, as an error message names it: "--renderer wavefront",
/// "--renderer megakernel (the default)".
std::string RendererFlag(RendererKind kind);

}  // namespace aperture
