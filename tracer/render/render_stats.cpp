#include "tracer/render/render_stats.h"

namespace aperture {

std::vector<uint64_t> RenderStats::PathsAlivePerBounce() const {
    std::vector<uint64_t> alive;
    // alive[b] = sum over k > b of histogram[k]; trailing zeros are dropped.
    uint64_t running = 0;
    for (size_t k = pathLengthHistogram.size(); k-- > 1;) {
        running += pathLengthHistogram[k];
        alive.insert(alive.begin(), running);
    }
    while (!alive.empty() && alive.back() == 0)
        alive.pop_back();
    return alive;
}

}  // namespace aperture
