// Command-line options of `aperture render`, parsed by hand (no dependency): every flag's
// value is checked here so a bad flag fails before any work starts.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace aperture {

struct RenderOptions {
    std::string scene;
    std::vector<std::string> outputs;    // -o, repeatable; empty = derived from the scene's FILE
    std::optional<int64_t> spp;          // default: the scene's ITERATIONS
    double timeLimit = 0.0;              // seconds, 0 = none
    std::optional<double> batchSeconds;  // --batch-seconds: RenderSettings::targetBatchSeconds
    uint32_t seed = 0;
    std::optional<int> width, height;  // --res WxH
    uint32_t maxDepth = 8;
    bool maxDepthGiven = false;       // --max-depth was given: it wins over the scene's DEPTH
    std::string integrator = "path";  // path | direct
    std::string integratorImpl = "megakernel";  // megakernel | wavefront
    std::optional<std::string>
        compaction;  // wavefront: none | atomic | subgroup | scan; unset: DefaultCompaction
    std::string materialSort = "off";     // wavefront: off | bin (--material-sort)
    uint32_t pathSlots = 0;               // wavefront: --path-slots; 0 = its default
    std::string kernel = "auto";          // --kernel auto|generic|specialized|baked
    std::string geometry = "auto";        // --geometry auto|storage|uniform|shared (megakernel)
    std::string regenerate = "auto";      // --regenerate auto|on|off (megakernel)
    std::string sampler = "independent";  // --sampler independent|stratified|sobol (megakernel)
    std::string lightSampling = "area";   // --light-sampling area|solid-angle (megakernel)
    std::optional<int> frame;             // --frame N; default: every camera frame
    bool motionBlur = false;              // --motion-blur: shutter from frame N to N + 1
    std::string device;                   // --device INDEX|NAME (or APERTURE_DEVICE)
    std::string devices;         // --devices all|LIST: several devices (multi_device_render.h)
    bool deterministic = false;  // --deterministic: with --devices, a fixed chunk grid
    int64_t chunkSpp = 0;        // --chunk-spp N: that grid's chunk; 0 = spp / 32
    std::string stats;           // --stats FILE.json
    bool strict = false;
    std::string edition;  // --edition: the scene format's edition; empty = detected
    bool validate = false;
    bool quiet = false;
    bool dryRun = false;  // --dry-run: check scene and flags, render nothing
};

/// A usage error: the message says what is wrong; the caller prints usage and exits 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The whole of `text` as an integer in [min, max], else a UsageError naming `flag`.
int64_t ParseIntegerFlag(const std::string& flag, const std::string& text, int64_t min,
                         int64_t max);

/// "WxH" (each 1..16384), else a UsageError naming `flag`.
void ParseResolutionFlag(const std::string& flag, const std::string& text, int* width, int* height);

/// Parses the arguments after "render" and checks their combinations (CheckFlagCombinations,
/// flag_checks.h). Throws UsageError.
RenderOptions ParseRenderOptions(const std::vector<std::string>& args);

extern const char* const kRenderUsage;

}  // namespace aperture
