// The host copy of a film that a render ends with when the device fails mid-render
// (vk::DeviceFault: a lost device, memory that ran out): the integrators' batch loops copy the
// film to the host after the first batch and then every RenderSettings::checkpointSeconds,
// and on a fault return that copy, as an interrupted render returns what it has. Shared by
// the megakernel and the wavefront (the multi-device renderer merges its devices' results).
// Header-only: a few lines, included by the integrators alone.
#pragma once

#include <utility>

#include "tracer/render/batching.h"
#include "tracer/render/film.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/render_stats.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/context.h"
#include "tracer/vk/device_fault.h"

namespace aperture {

class FilmCheckpoint {
public:
    /// After a batch that left `done` samples per pixel in sum and sumSq, `elapsed` seconds
    /// into the render whose counters so far are `stats`: copies the film to the host if the
    /// render goes on (done < s.spp) and this is the first batch or the last copy is
    /// s.checkpointSeconds old. A fault during the copy propagates; the previous copy stays.
    void AfterBatch(vk::Context& ctx, const vk::Buffer& sum, const vk::Buffer& sumSq,
                    const RenderSettings& s, int64_t done, const RenderStats& stats,
                    double elapsed) {
        if (done >= s.spp || (film_.spp > 0 && elapsed - lastCopy_ < s.checkpointSeconds))
            return;
        const double t0 = NowSeconds();
        FilmSums film = DownloadFilmSums(ctx, sum, sumSq, s.width, s.height, done);
        const double copy = NowSeconds() - t0;
        stats_ = stats;
        stats_.seconds = elapsed - copySeconds_;
        film_ = std::move(film);
        copySeconds_ += copy;
        lastCopy_ = elapsed + copy;
    }

    /// Seconds spent copying: read-back, not rendering, so kept out of RenderStats::seconds.
    double CopySeconds() const { return copySeconds_; }

    /// The error path: the last copy, with *stats the counters of the batches in it and
    /// deviceFault set to the fault's message. Rethrows the fault when nothing was copied yet
    /// (the render just fails).
    FilmSums Recover(const vk::DeviceFault& fault, RenderStats* stats) {
        if (film_.spp == 0)
            throw fault;
        if (stats) {
            *stats = stats_;
            stats->deviceFault = fault.what();
        }
        return std::move(film_);
    }

private:
    FilmSums film_;
    RenderStats stats_;
    double lastCopy_ = 0.0;
    double copySeconds_ = 0.0;
};

}  // namespace aperture
