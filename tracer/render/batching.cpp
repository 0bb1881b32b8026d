#include "tracer/render/batching.h"

#include <algorithm>
#include <chrono>

namespace aperture {

double NowSeconds() {
    using Clock = std::chrono::steady_clock;
    return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

int64_t MaxBatchForRayCounter(uint64_t pixels, uint32_t maxDepth) {
    const uint64_t raysPerSpp = pixels * (2 * uint64_t(maxDepth) + 2);
    return std::max<int64_t>(1, int64_t(((uint64_t(1) << 32) - 1) / raysPerSpp));
}

double DefaultBatchSeconds(VkPhysicalDeviceType device) {
    return device == VK_PHYSICAL_DEVICE_TYPE_CPU ? 1.0 : 0.2;
}

int64_t NextBatchSize(double targetSeconds, double batchSeconds, int64_t count, int64_t maxBatch) {
    const double perSample = batchSeconds / double(count);
    return std::clamp<int64_t>(int64_t(targetSeconds / std::max(perSample, 1e-9)), 1,
                               std::max<int64_t>(1, std::min(2 * count, maxBatch)));
}

int64_t BatchWithinTimeLimit(int64_t count, int64_t done, double elapsed, double timeLimit) {
    if (timeLimit <= 0.0)
        return count;
    if (elapsed >= timeLimit)
        return 0;
    if (done == 0)
        return count;
    // Compared in double before the cast: a clock that has not moved gives +inf, which fits.
    const double fits = (timeLimit - elapsed) / (elapsed / double(done));
    return std::clamp<int64_t>(fits < double(count) ? int64_t(fits) : count, 1, count);
}

void AddBatchCounters(const gpu::GpuCounters& c, RenderStats& stats) {
    stats.rays += c.rays;
    stats.nonFiniteSamples += c.nonFiniteSamples;
    for (uint32_t i = 0; i < gpu::kPathLengthBins; ++i)
        stats.pathLengthHistogram[i] += c.pathLength[i];
    stats.batches++;
}

}  // namespace aperture
