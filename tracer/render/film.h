// From per-pixel sums to images: the mean radiance and the variance of that mean.
#pragma once

#include "tracer/io/image.h"
#include "tracer/render/film_sums.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/context.h"

namespace aperture {

/// Mean radiance per pixel over its finite samples (0 where there are none).
ImageRGB FilmMean(const FilmSums& film);

/// Unbiased variance of the per-pixel mean, s^2 / n; +inf where fewer than 2 samples.
ImageRGB FilmVarianceOfMean(const FilmSums& film);

/// Reads back the per-pixel sums a render accumulated on the device (width x height vec4 in
/// each buffer), for the film of `spp` samples per pixel.
FilmSums DownloadFilmSums(vk::Context& ctx, const vk::Buffer& sum, const vk::Buffer& sumSq,
                          int width, int height, int64_t spp);

}  // namespace aperture
