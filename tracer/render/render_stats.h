// The counters a render collects for the log, the stats file and the EXR header.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace aperture {

/// An adaptive render's split (--adaptive): the pilot's samples per pixel, dropped from the
/// image, and the samples each pixel got after it. pilotSpp 0: not adaptive.
struct AdaptiveStats {
    int64_t pilotSpp = 0;
    uint32_t minCount = 0;
    uint32_t medianCount = 0;
    uint32_t maxCount = 0;
};

struct RenderStats {
    double seconds = 0.0;  // wall time of the batches, excluding set-up and read-back
    uint64_t rays = 0;
    uint64_t nonFiniteSamples = 0;
    std::vector<uint64_t> pathLengthHistogram;  // see GpuCounters::pathLength
    int batches = 0;
    // GPU seconds of the batches from timestamp queries (0 where the device has none), the
    // clock both integrators are compared by. Wavefront integrator only: GPU seconds per
    // stage, in kernel order (generate, extend, sort, shade, compact, accumulate), and the
    // paths extended in each iteration of a batch (summed over batches).
    double gpuSeconds = 0.0;
    std::vector<std::pair<std::string, double>> stageSeconds;
    std::vector<uint64_t> pathsPerIteration;
    // Wavefront only: bytes each stage's loads and stores name (wavefront_traffic.h), in the
    // order of stageSeconds. bandwidth: the device's copy bandwidth in bytes per second, set by
    // whoever reports the roofline (MeasureCopyBandwidth; 0 = not measured): a stage's bytes
    // over it is the time the stage would take bound by memory alone.
    std::vector<std::pair<std::string, double>> stageBytes;
    double bandwidth = 0.0;
    // Set when the device failed mid-render (vk::DeviceFault's message): the film returned is
    // the last host checkpoint, with its own spp.
    std::string deviceFault;
    AdaptiveStats adaptive;

    /// Paths alive at bounce b: those that hit more than b surfaces.
    std::vector<uint64_t> PathsAlivePerBounce() const;
};

}  // namespace aperture
