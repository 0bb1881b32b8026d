#include "tracer/render/film.h"

#include <algorithm>
#include <limits>

namespace aperture {

namespace {

ImageRGB MakeImage(const FilmSums& film) {
    ImageRGB image;
    image.width = film.width;
    image.height = film.height;
    image.rgb.assign(size_t(film.width) * size_t(film.height) * 3, 0.0f);
    return image;
}

}  // namespace

ImageRGB FilmMean(const FilmSums& film) {
    ImageRGB image = MakeImage(film);
    for (size_t i = 0; i < film.sum.size(); ++i) {
        const double n = film.sum[i].a;
        if (n <= 0.0)
            continue;
        for (int c = 0; c < 3; ++c)
            image.rgb[3 * i + c] = float(double(film.sum[i][c]) / n);
    }
    return image;
}

ImageRGB FilmVarianceOfMean(const FilmSums& film) {
    ImageRGB image = MakeImage(film);
    for (size_t i = 0; i < film.sum.size(); ++i) {
        const double n = film.sum[i].a;
        for (int c = 0; c < 3; ++c) {
            if (n < 2.0) {
                image.rgb[3 * i + c] = std::numeric_limits<float>::infinity();
                continue;
            }
            const double mean = double(film.sum[i][c]) / n;
            const double sampleVariance =
                std::max(0.0, (double(film.sumSq[i][c]) - n * mean * mean) / (n - 1.0));
            image.rgb[3 * i + c] = float(sampleVariance / n);
        }
    }
    return image;
}

FilmSums DownloadFilmSums(vk::Context& ctx, const vk::Buffer& sum, const vk::Buffer& sumSq,
                          int width, int height, int64_t spp) {
    const size_t pixels = size_t(width) * size_t(height);
    FilmSums film{.width = width, .height = height, .spp = spp};
    film.sum.resize(pixels);
    film.sumSq.resize(pixels);
    vk::DownloadBuffer(ctx, sum, film.sum.data(), pixels * sizeof(glm::vec4));
    vk::DownloadBuffer(ctx, sumSq, film.sumSq.data(), pixels * sizeof(glm::vec4));
    return film;
}

}  // namespace aperture
