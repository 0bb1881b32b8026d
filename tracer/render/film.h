// From per-pixel sums to images: the mean radiance and the variance of that mean.
#pragma once

#include "tracer/io/image.h"
#include "tracer/render/path_tracer.h"

namespace aperture {

/// Mean radiance per pixel over its finite samples (0 where there are none).
ImageRGB FilmMean(const FilmSums& film);

/// Unbiased variance of the per-pixel mean, s^2 / n; +inf where fewer than 2 samples.
ImageRGB FilmVarianceOfMean(const FilmSums& film);

}  // namespace aperture
