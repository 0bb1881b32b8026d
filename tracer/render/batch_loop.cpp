#include "tracer/render/batch_loop.h"

#include <algorithm>

namespace aperture {

int64_t RunBatchLoop(vk::Context& ctx, const RenderSettings& s, int64_t maxBatch,
                     const ProgressFn& progress, const std::atomic<bool>* stop,
                     const vk::Buffer& sum, const vk::Buffer& sumSq, FilmCheckpoint& checkpoint,
                     RenderStats& stats, const BatchFn& runBatch) {
    int64_t done = 0;
    int64_t batch = 1;
    const double start = NowSeconds();
    while (done < s.spp && !(stop && stop->load())) {
        int64_t count = BatchWithinTimeLimit(std::min(batch, s.spp - done), done,
                                             NowSeconds() - start, s.timeLimit);
        if (count == 0)
            break;
        count = std::min(count, maxBatch);
        const double t0 = NowSeconds();
        runBatch(done, count);
        const double batchSeconds = NowSeconds() - t0;
        done += count;
        if (progress)
            progress(done, NowSeconds() - start);
        batch = NextBatchSize(s.targetBatchSeconds, batchSeconds, count, maxBatch);
        checkpoint.AfterBatch(ctx, sum, sumSq, s, done, stats, NowSeconds() - start);
    }
    stats.seconds = NowSeconds() - start - checkpoint.CopySeconds();
    return done;
}

}  // namespace aperture
