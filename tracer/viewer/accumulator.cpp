#include "tracer/viewer/accumulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tracer/io/png_io.h"

namespace aperture::viewer {

void Accumulator::Reset(int width, int height) {
    total_.width = width;
    total_.height = height;
    total_.spp = 0;
    total_.sum.assign(size_t(width) * size_t(height), glm::vec4(0.0f));
    total_.sumSq.assign(size_t(width) * size_t(height), glm::vec4(0.0f));
}

void Accumulator::Add(const FilmSums& batch) {
    if (batch.width != total_.width || batch.height != total_.height ||
        batch.sum.size() != total_.sum.size() || batch.sumSq.size() != total_.sumSq.size()) {
        throw std::invalid_argument("Accumulator::Add: the batch is not the accumulated size");
    }
    for (size_t i = 0; i < total_.sum.size(); ++i) {
        total_.sum[i] += batch.sum[i];
        total_.sumSq[i] += batch.sumSq[i];
    }
    total_.spp += batch.spp;
}

std::vector<uint8_t> ToneMap(const FilmSums& film, float exposureStops, bool bgra) {
    const float scale = std::exp2(exposureStops);
    std::vector<uint8_t> out(film.sum.size() * 4);
    for (size_t i = 0; i < film.sum.size(); ++i) {
        const glm::vec4 s = film.sum[i];
        uint8_t rgb[3] = {0, 0, 0};
        if (s.a > 0.0f) {
            for (int c = 0; c < 3; ++c)
                rgb[c] = LinearToSrgb8(s[c] / s.a * scale);
        }
        out[4 * i + 0] = bgra ? rgb[2] : rgb[0];
        out[4 * i + 1] = rgb[1];
        out[4 * i + 2] = bgra ? rgb[0] : rgb[2];
        out[4 * i + 3] = 255;
    }
    return out;
}

std::vector<uint8_t> FitToExtent(const std::vector<uint8_t>& image, int width, int height,
                                 int dstWidth, int dstHeight) {
    std::vector<uint8_t> out(size_t(dstWidth) * size_t(dstHeight) * 4, 0);
    if (width <= 0 || height <= 0 || dstWidth <= 0 || dstHeight <= 0)
        return out;
    for (size_t i = 3; i < out.size(); i += 4)
        out[i] = 255;
    const double scale = std::min(double(dstWidth) / width, double(dstHeight) / height);
    const int w = std::max(1, int(std::lround(width * scale)));
    const int h = std::max(1, int(std::lround(height * scale)));
    const int x0 = (dstWidth - w) / 2, y0 = (dstHeight - h) / 2;
    for (int y = 0; y < h; ++y) {
        const int sy = std::min(height - 1, int((y + 0.5) / scale));
        for (int x = 0; x < w; ++x) {
            const int sx = std::min(width - 1, int((x + 0.5) / scale));
            const uint8_t* src = &image[(size_t(sy) * width + sx) * 4];
            std::copy(src, src + 4, &out[(size_t(y0 + y) * dstWidth + (x0 + x)) * 4]);
        }
    }
    return out;
}

}  // namespace aperture::viewer
