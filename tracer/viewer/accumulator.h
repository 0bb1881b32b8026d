// Progressive accumulation on the host: each MegakernelRenderer::Render call is an independent
// batch (its own seed), and the sums of independent batches are the sums of one longer render, so
// FilmMean and FilmVarianceOfMean of the total are exactly what `aperture render` would write
// for that many samples. Also the display path: exposure, sRGB and fitting into the window.
#pragma once

#include <cstdint>
#include <vector>

#include "tracer/render/film_sums.h"

namespace aperture::viewer {

class Accumulator {
public:
    /// Forgets every sample; the next batch must be width x height.
    void Reset(int width, int height);
    /// Adds a batch of the current size. Throws std::invalid_argument for another size.
    void Add(const FilmSums& batch);
    const FilmSums& Sums() const { return total_; }
    int64_t Spp() const { return total_.spp; }

private:
    FilmSums total_;
};

/// The mean times 2^exposureStops through the sRGB curve, 8-bit, 4 bytes a pixel (RGBA, or
/// BGRA when `bgra`), row 0 at the top; alpha 255. Pixels without samples are black.
std::vector<uint8_t> ToneMap(const FilmSums& film, float exposureStops, bool bgra);

/// Fits a width x height 4-byte image into a dstWidth x dstHeight one, keeping its aspect
/// ratio (nearest pixel, centred, black bars): the swapchain copy needs exactly its extent.
std::vector<uint8_t> FitToExtent(const std::vector<uint8_t>& image, int width, int height,
                                 int dstWidth, int dstHeight);

}  // namespace aperture::viewer
