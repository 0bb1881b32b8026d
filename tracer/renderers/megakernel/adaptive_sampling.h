// Adaptive sampling (--adaptive, megakernel): a pilot pass estimates each pixel's relative
// variance a_i, then the rest of the budget is spread so that pixel i gets samples in
// proportion to a relative standard deviation, the allocation that minimises the image's relMSE
// for a given number of samples (minimise sum a_i / n_i subject to sum n_i = B: n_i ~
// sqrt(a_i)). The deviation is that of the pixel's tile (the kernel's 8x8 workgroup), sqrt of
// the tile's mean a_i, so that a tile's pixels get the same count (within one): the lanes of a
// SIMD group run as long as their longest pixel, and per-pixel counts left most lanes idle
// (docs/notes/adaptive-sampling.md has the numbers). A tile's mean is also a far steadier
// estimate than one pixel's few pilot samples give.
//
// Unbiased by construction: the counts are a function of the pilot's samples alone, and the
// image is the mean of the samples drawn after the pilot only. Given the pilot, a pixel's
// estimate is the average of n_i i.i.d. samples (their own sample indices, so their own RNG
// streams) with n_i fixed before any of them is drawn, so its expectation is the pixel's
// value whatever n_i is. Adding the pilot's samples to that mean would make the weights depend
// on the values they weight (a pixel whose pilot ran high would be averaged differently), so
// they are spent on the estimate of the counts and then dropped.
#pragma once

#include <cstdint>
#include <vector>

#include "tracer/render/film_sums.h"
#include "tracer/render/render_stats.h"

namespace aperture {

/// The pilot's samples per pixel for a budget of `spp`: a sixteenth of it, at least
/// min(4, spp/2) so that each pixel has a variance and at least half the budget is left, and at
/// most 32, past which the tile's estimate (of 64 pixels' samples) improves little and the
/// dropped samples cost more. 0 when spp < kMinAdaptiveSpp (too few samples to split).
int64_t AdaptivePilotSpp(int64_t spp);

/// The smallest budget --adaptive accepts: 2 pilot samples (a variance needs 2) and 2 more.
inline constexpr int64_t kMinAdaptiveSpp = 4;

struct AdaptiveBounds {
    // Each pixel gets at least floorFraction x (mean count), and at least 1: the pilot's 2-64
    // samples can miss a rare bright path, and a pixel it wrongly calls smooth would otherwise
    // be left with one sample.
    double floorFraction = 0.25;
    // ... and at most capFactor x (mean count): on a GPU a tile's threads run its count in
    // series, so the largest count bounds the render's time once the other tiles are done;
    // a tile the pilot saw as near black but noisy would otherwise take far more. With exact
    // variances no shipped scene's tiles need more than 2.5x (docs/notes/adaptive-sampling.md).
    double capFactor = 4.0;
    // The side of the square tiles whose pixels share a weight: the kernel's workgroup.
    int tile = 8;
};

/// The samples each pixel gets after the pilot (row-major, as the film): they add up to
/// exactly restSpp x pixels, each is within the bounds, and they grow with the square root of
/// the pilot's relative variance sum_c var_c / (mean_c^2 + 0.01) (the relMSE metric's epsilon,
/// python/aperture_tools/image_metrics.py) averaged over the pixel's tile. A pilot that sees
/// no variance anywhere gives every pixel restSpp. Deterministic: the same pilot gives the same
/// counts.
std::vector<uint32_t> AllocateAdaptiveSamples(const FilmSums& pilot, int64_t restSpp,
                                              const AdaptiveBounds& bounds = {});

/// The pilot's spp and the counts' minimum, median and maximum, for --stats.
AdaptiveStats SummarizeAdaptive(int64_t pilotSpp, const std::vector<uint32_t>& counts);

}  // namespace aperture
