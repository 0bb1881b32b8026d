// One frame rendered in-process, for callers that want the pixels rather than files (the
// Python module, python/module/): the same steps as `aperture render` (scene load, DEPTH,
// device choice, RenderSettingsFor, MakeRenderer, the film's mean and variance, StatsJson),
// with the options from the same ParseRenderOptions, so a flag means the same in both.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "apps/options.h"
#include "tracer/io/exr_io.h"
#include "tracer/io/image.h"

namespace aperture {

struct SessionResult {
    ImageRGB image;                    // the film's mean radiance
    std::optional<ImageRGB> variance;  // variance of the mean; only under --sampler independent
                                       // (the CLI's EXR omits it otherwise, and says why)
    std::string statsJson;             // what `--stats FILE` writes (StatsJson)
    ExrMetadata metadata;              // the EXR's header attributes
    int frame = 0;
    int64_t spp = 0;                 // samples per pixel rendered (fewer when interrupted)
    bool interrupted = false;        // *stop became true before the target was reached
    std::string deviceFault;         // non-empty: the render stopped on a device fault
    std::vector<std::string> notes;  // what the CLI prints as info (depth, device, report)
};

/// Progress after each batch: samples per pixel done, the target (0: a time limit only) and
/// the seconds so far.
using SessionProgress = std::function<void(int64_t sppDone, int64_t sppTotal, double seconds)>;

/// Renders one frame of o.scene (--frame, default 0) with the options `o`; writes the -o
/// outputs and --stats as the CLI does (nothing when none are given). With sceneText the scene
/// is that text instead of the file (any edition; o.scene names it in diagnostics, a `.json`
/// name reads it as JSON; mesh paths resolve against the working folder). The render stops
/// after the batch in which *stop becomes true (stop may be null). Throws SceneError for a bad
/// scene, UsageError for an option the scene contradicts, std::runtime_error otherwise.
SessionResult RenderSession(const RenderOptions& o, const SessionProgress& progress,
                            const std::atomic<bool>* stop, const std::string* sceneText = nullptr);

/// The Vulkan devices, as `aperture list-devices` prints them.
std::vector<std::string> DeviceDescriptions();

}  // namespace aperture
