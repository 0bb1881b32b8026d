// The batch loop both renderers run (MegakernelRenderer, WavefrontRenderer): batches of samples per
// pixel sized towards RenderSettings::targetBatchSeconds, the last one shrunk to the time
// limit, progress and a film checkpoint after each, until the render's samples are done or
// *stop is set. Each renderer supplies only what one batch records.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "tracer/render/batching.h"
#include "tracer/render/film_checkpoint.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/render_stats.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/context.h"

namespace aperture {

/// Renders samples [done, done + count) of this render (RenderSettings::firstSample not
/// included) into the film and adds the batch's counters to the render's stats.
using BatchFn = std::function<void(int64_t done, int64_t count)>;

/// Runs the batches of one render of `s` (at most maxBatch spp each) into the film `sum`,
/// `sumSq`. Returns the samples per pixel done; sets stats.seconds to the loop's time less
/// the checkpoints' copies. A vk::DeviceFault propagates (the caller recovers `checkpoint`).
int64_t RunBatchLoop(vk::Context& ctx, const RenderSettings& s, int64_t maxBatch,
                     const ProgressFn& progress, const std::atomic<bool>* stop,
                     const vk::Buffer& sum, const vk::Buffer& sumSq, FilmCheckpoint& checkpoint,
                     RenderStats& stats, const BatchFn& runBatch);

}  // namespace aperture
