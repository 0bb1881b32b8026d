#include "tracer/viewer/accumulator.h"

#include <gtest/gtest.h>

#include "tracer/render/film.h"

namespace aperture::viewer {
namespace {

FilmSums Batch(int w, int h, int64_t spp, float value) {
    FilmSums f;
    f.width = w;
    f.height = h;
    f.spp = spp;
    f.sum.assign(size_t(w) * h, glm::vec4(value * spp, value * spp, value * spp, float(spp)));
    f.sumSq.assign(size_t(w) * h, glm::vec4(value * value * spp));
    return f;
}

TEST(Accumulator, SumsOfBatchesAreTheSumsOfOneRender) {
    Accumulator acc;
    acc.Reset(2, 1);
    acc.Add(Batch(2, 1, 3, 1.0f));
    acc.Add(Batch(2, 1, 1, 5.0f));
    EXPECT_EQ(acc.Spp(), 4);
    // Samples 1, 1, 1, 5: mean 2, sample variance (1 + 1 + 1 + 9) / 3 = 4, of the mean 4 / 4.
    const ImageRGB mean = FilmMean(acc.Sums());
    const ImageRGB var = FilmVarianceOfMean(acc.Sums());
    EXPECT_FLOAT_EQ(mean.rgb[0], 2.0f);
    EXPECT_FLOAT_EQ(var.rgb[0], 4.0f / 4.0f);
}

TEST(Accumulator, ResetForgetsAndRejectsOtherSizes) {
    Accumulator acc;
    acc.Reset(2, 2);
    acc.Add(Batch(2, 2, 2, 1.0f));
    acc.Reset(2, 2);
    EXPECT_EQ(acc.Spp(), 0);
    EXPECT_FLOAT_EQ(acc.Sums().sum[0].a, 0.0f);
    EXPECT_THROW(acc.Add(Batch(3, 2, 1, 1.0f)), std::invalid_argument);
}

TEST(ToneMap, ExposureSrgbAndByteOrder) {
    FilmSums f = Batch(2, 1, 1, 0.25f);
    f.sum[1] = glm::vec4(0.0f);                                 // no samples: black
    const std::vector<uint8_t> rgba = ToneMap(f, 2.0f, false);  // 0.25 * 4 = 1.0 -> 255
    EXPECT_EQ(rgba[0], 255);
    EXPECT_EQ(rgba[3], 255);
    EXPECT_EQ(rgba[4], 0);
    EXPECT_EQ(rgba[7], 255);
    f.sum[0] = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
    const std::vector<uint8_t> bgra = ToneMap(f, 0.0f, true);
    EXPECT_EQ(bgra[0], 0);    // blue first
    EXPECT_EQ(bgra[2], 255);  // red third
    // Linear 0.5 is sRGB 188: display encoding, not a linear scale.
    f.sum[0] = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    EXPECT_EQ(ToneMap(f, 0.0f, false)[0], 188);
}

TEST(FitToExtent, SameSizeIsACopyAndOtherSizesLetterbox) {
    std::vector<uint8_t> image(2 * 1 * 4);
    for (size_t i = 0; i < image.size(); ++i)
        image[i] = uint8_t(10 + i);
    EXPECT_EQ(FitToExtent(image, 2, 1, 2, 1), image);
    // 2x1 into 4x4: scaled 2x to 4x2, centred with a black row above and below.
    const std::vector<uint8_t> out = FitToExtent(image, 2, 1, 4, 4);
    ASSERT_EQ(out.size(), 4u * 4u * 4u);
    EXPECT_EQ(out[0], 0);                 // row 0: bar
    EXPECT_EQ(out[3], 255);               // opaque bar
    EXPECT_EQ(out[(1 * 4 + 0) * 4], 10);  // row 1, x 0: source pixel 0
    EXPECT_EQ(out[(1 * 4 + 1) * 4], 10);
    EXPECT_EQ(out[(2 * 4 + 3) * 4], 14);  // row 2, x 3: source pixel 1
    EXPECT_EQ(out[(3 * 4 + 3) * 4], 0);   // row 3: bar
}

}  // namespace
}  // namespace aperture::viewer
