// What every renderer's batch loop shares (MegakernelRenderer, WavefrontRenderer, DeviceScheduler):
// the clock, the batch cap the shaders' 32-bit counters impose, the adaptive batch size, the last
// batch shrunk to the time limit and the accumulation of the per-batch GPU counters into
// RenderStats.
#pragma once

#include <volk.h>

#include <cstdint>
#include <functional>

#include "shaders/shared/gpu_types.h"
#include "tracer/render/render_stats.h"

namespace aperture {

/// Called after each batch with the samples per pixel done so far and the elapsed seconds.
using ProgressFn = std::function<void(int64_t sppDone, double seconds)>;

/// Seconds on a monotonic clock.
double NowSeconds();

/// How long a megakernel batch aims to run where --batch-seconds is left out: 0.2 s on GPUs, well
/// under a display watchdog; 1 s on CPU devices, which have none and pay a fixed cost per submit
/// (lavapipe, sample scene at 800x800: 6.3-7.1 M samples/s in the 1-spp batches that 0.2 s
/// gave, 8.0 M in batches of 1 s; docs/notes/sampling-error.md). The CLI gives the wavefront
/// and --devices the GPUs' length (apps/render_setup.cpp).
double DefaultBatchSeconds(VkPhysicalDeviceType device);

/// Most samples per pixel one batch may take so that its rays (at most 2 per bounce plus the
/// camera ray per sample) stay below 2^32, the range of the shaders' ray counter.
int64_t MaxBatchForRayCounter(uint64_t pixels, uint32_t maxDepth);

/// The next batch's samples per pixel: towards targetSeconds per submit at the speed the last
/// batch (`count` spp in `batchSeconds`) ran, at most twice the last, so that a slow first
/// estimate (JIT, caches) cannot overshoot; in [1, maxBatch].
int64_t NextBatchSize(double targetSeconds, double batchSeconds, int64_t count, int64_t maxBatch);

/// The samples per pixel the next batch takes under a time limit, where the batch loop would take
/// `count`, `done` spp and `elapsed` seconds into the render: `count` without a limit
/// (timeLimit <= 0) or before a batch has shown the speed (done == 0); 0 once elapsed reaches
/// the limit (the render ends); else as many as fit in the time left at the speed so far, in
/// [1, count], so that the last batch ends the render near the limit.
int64_t BatchWithinTimeLimit(int64_t count, int64_t done, double elapsed, double timeLimit);

/// Adds one batch's counters (rays, dropped samples, path lengths) to `stats`, whose
/// pathLengthHistogram has gpu::kPathLengthBins entries.
void AddBatchCounters(const gpu::GpuCounters& counters, RenderStats& stats);

}  // namespace aperture
