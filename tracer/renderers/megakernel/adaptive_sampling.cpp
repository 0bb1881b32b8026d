#include "tracer/renderers/megakernel/adaptive_sampling.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace aperture {

namespace {

// relMSE = mean (x - r)^2 / (r^2 + eps): python/aperture_tools/image_metrics.py's epsilon, so
// the weights minimise the error the experiments report.
constexpr double kRelMseEpsilon = 0.01;

// The pilot's relative variance of one sample, summed over the channels; negative where the
// pilot has fewer than 2 finite samples and so no estimate.
double RelativeVariance(const glm::vec4& sum, const glm::vec4& sumSq) {
    const double n = sum.a;
    if (n < 2.0)
        return -1.0;
    double a = 0.0;
    for (int c = 0; c < 3; ++c) {
        const double mean = double(sum[c]) / n;
        const double var = std::max(0.0, (double(sumSq[c]) - n * mean * mean) / (n - 1.0));
        a += var / (mean * mean + kRelMseEpsilon);
    }
    return a;
}

}  // namespace

int64_t AdaptivePilotSpp(int64_t spp) {
    if (spp < kMinAdaptiveSpp)
        return 0;
    return std::min<int64_t>(std::max(spp / 16, std::min<int64_t>(4, spp / 2)), 32);
}

std::vector<uint32_t> AllocateAdaptiveSamples(const FilmSums& pilot, int64_t restSpp,
                                              const AdaptiveBounds& bounds) {
    const size_t pixels = pilot.sum.size();
    if (restSpp < 1 || pilot.sumSq.size() != pixels)
        throw std::invalid_argument("AllocateAdaptiveSamples: no samples to allocate");
    const double mean = double(restSpp);
    const double lo = std::ceil(std::max(1.0, bounds.floorFraction * mean));
    const double hi = std::max(lo, std::floor(std::min(bounds.capFactor * mean, 2147483647.0)));
    if (lo > mean || hi < mean)
        throw std::invalid_argument("AllocateAdaptiveSamples: bounds exclude the mean count");

    // Each tile's sum of its pixels' relative variances, and how many have an estimate.
    const int width = pilot.width, height = int(pixels / size_t(std::max(pilot.width, 1)));
    const int tile = std::max(bounds.tile, 1);
    const int tilesX = (width + tile - 1) / tile, tilesY = (height + tile - 1) / tile;
    std::vector<double> tileSum(size_t(tilesX) * size_t(tilesY), 0.0);
    std::vector<double> tileKnown(tileSum.size(), 0.0);
    // Every pixel's tile, once: the loops below run over all pixels of an 800x800 film and
    // stay within a few milliseconds, which the render's time includes.
    std::vector<uint32_t> tileOf(pixels);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x)
            tileOf[size_t(y) * size_t(width) + size_t(x)] =
                uint32_t((y / tile) * tilesX + x / tile);
    }
    for (size_t i = 0; i < pixels; ++i) {
        const double a = RelativeVariance(pilot.sum[i], pilot.sumSq[i]);
        if (a >= 0.0) {
            tileSum[tileOf[i]] += a;
            tileKnown[tileOf[i]] += 1.0;
        }
    }
    // From here on per tile, which keeps the search below cheap at any resolution: a tile's
    // pixels share its weight and target, and their counts differ by the rounding alone.
    const size_t tiles = tileSum.size();
    std::vector<double> size(tiles, 0.0);  // pixels per tile (smaller at the border)
    for (size_t i = 0; i < pixels; ++i)
        size[tileOf[i]] += 1.0;
    double known = 0.0, knownSum = 0.0;
    std::vector<double> w(tiles, -1.0);
    for (size_t t = 0; t < tiles; ++t) {
        if (tileKnown[t] > 0.0) {
            w[t] = std::sqrt(tileSum[t] / tileKnown[t]);
            known += tileKnown[t];
            knownSum += tileKnown[t] * w[t];
        }
    }
    if (knownSum <= 0.0)
        return std::vector<uint32_t>(pixels, uint32_t(restSpp));
    // A tile without an estimate gets the pixels' average weight; a zero weight becomes a tiny
    // one so that the clamped sum below rises to hi x pixels and any budget can be spent.
    const double average = knownSum / known;
    for (double& x : w)
        x = x < 0.0 ? average : std::max(x, 1e-9 * average);

    // n = clamp(lambda w, lo, hi) with lambda such that the counts add up to the budget: the
    // sum grows with lambda, from lo x pixels (<= budget) to hi x pixels (>= budget).
    const double budget = mean * double(pixels);
    auto total = [&](double lambda) {
        double t = 0.0;
        for (size_t k = 0; k < tiles; ++k)
            t += size[k] * std::clamp(lambda * w[k], lo, hi);
        return t;
    };
    double a = 0.0, b = hi / *std::min_element(w.begin(), w.end());
    for (int it = 0; it < 200 && b - a > 1e-12 * b; ++it) {
        const double m = 0.5 * (a + b);
        (total(m) < budget ? a : b) = m;
    }
    std::vector<uint32_t> tileCount(tiles);
    std::vector<double> fraction(tiles);
    int64_t assigned = 0;
    for (size_t t = 0; t < tiles; ++t) {
        const double target = std::clamp(b * w[t], lo, hi);
        tileCount[t] = uint32_t(std::floor(target));
        fraction[t] = target - std::floor(target);
        assigned += int64_t(tileCount[t]) * int64_t(size[t]);
    }
    std::vector<uint32_t> counts(pixels);
    for (size_t i = 0; i < pixels; ++i)
        counts[i] = tileCount[tileOf[i]];
    // Rounding: the remainder goes one sample at a time to the pixels of the tiles with the
    // largest fractional parts (or is taken from the smallest), tile and then pixel order
    // breaking ties, so the total is exact.
    int64_t remainder = restSpp * int64_t(pixels) - assigned;
    std::vector<size_t> order(tiles);
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
        return remainder > 0 ? fraction[x] > fraction[y] : fraction[x] < fraction[y];
    });
    while (remainder != 0) {
        for (size_t t = 0; t < tiles && remainder != 0; ++t) {
            const int x0 = int(order[t] % size_t(tilesX)) * tile;
            const int y0 = int(order[t] / size_t(tilesX)) * tile;
            for (int y = y0; y < std::min(y0 + tile, height) && remainder != 0; ++y) {
                for (int x = x0; x < std::min(x0 + tile, width) && remainder != 0; ++x) {
                    uint32_t& c = counts[size_t(y) * size_t(width) + size_t(x)];
                    if (remainder > 0 && c < uint32_t(hi)) {
                        ++c;
                        --remainder;
                    } else if (remainder < 0 && c > uint32_t(lo)) {
                        --c;
                        ++remainder;
                    }
                }
            }
        }
    }
    return counts;
}

AdaptiveStats SummarizeAdaptive(int64_t pilotSpp, const std::vector<uint32_t>& counts) {
    AdaptiveStats s{.pilotSpp = pilotSpp};
    if (counts.empty())
        return s;
    std::vector<uint32_t> sorted = counts;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    s.medianCount = sorted[sorted.size() / 2];
    const auto [mn, mx] = std::minmax_element(counts.begin(), counts.end());
    s.minCount = *mn;
    s.maxCount = *mx;
    return s;
}

}  // namespace aperture
