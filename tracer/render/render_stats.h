// The counters a render collects for the log, the stats file and the EXR header.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace aperture {

struct RenderStats {
    double seconds = 0.0;  // wall time of the batches, excluding set-up and read-back
    uint64_t rays = 0;
    uint64_t nonFiniteSamples = 0;
    std::vector<uint64_t> pathLengthHistogram;  // see GpuCounters::pathLength
    int batches = 0;
    // Wavefront integrator only: GPU seconds per stage from timestamp queries, in kernel
    // order (generate, extend, shade, compact, accumulate), their sum, and the paths
    // extended in each iteration of a batch (summed over batches).
    std::vector<std::pair<std::string, double>> stageSeconds;
    double gpuSeconds = 0.0;
    std::vector<uint64_t> pathsPerIteration;

    /// Paths alive at bounce b: those that hit more than b surfaces.
    std::vector<uint64_t> PathsAlivePerBounce() const;
};

}  // namespace aperture
