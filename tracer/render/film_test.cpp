#include "tracer/render/film.h"

#include <gtest/gtest.h>

#include <cmath>

namespace aperture {
namespace {

TEST(Film, MeanAndVarianceOfTheMeanFromSums) {
    // One pixel with the samples 1, 2, 3, 6 in red: mean 3, sample variance 14/3, /4.
    FilmSums film;
    film.width = 1;
    film.height = 1;
    film.spp = 4;
    film.sum = {glm::vec4(12.0f, 0.0f, 4.0f, 4.0f)};
    film.sumSq = {glm::vec4(50.0f, 0.0f, 4.0f, 0.0f)};
    const ImageRGB mean = FilmMean(film);
    const ImageRGB var = FilmVarianceOfMean(film);
    EXPECT_FLOAT_EQ(mean.rgb[0], 3.0f);
    EXPECT_FLOAT_EQ(mean.rgb[2], 1.0f);
    EXPECT_FLOAT_EQ(var.rgb[0], (14.0f / 3.0f) / 4.0f);
    EXPECT_FLOAT_EQ(var.rgb[1], 0.0f);
    EXPECT_FLOAT_EQ(var.rgb[2], 0.0f);
}

TEST(Film, DroppedSamplesDoNotDiluteTheMean) {
    // 4 samples taken, 1 non-finite and dropped: the mean is over the 3 finite ones.
    FilmSums film;
    film.width = 1;
    film.height = 1;
    film.spp = 4;
    film.sum = {glm::vec4(3.0f, 3.0f, 3.0f, 3.0f)};
    film.sumSq = {glm::vec4(3.0f, 3.0f, 3.0f, 0.0f)};
    EXPECT_FLOAT_EQ(FilmMean(film).rgb[0], 1.0f);
}

TEST(Film, VarianceIsInfiniteWithFewerThanTwoSamples) {
    FilmSums film;
    film.width = 2;
    film.height = 1;
    film.spp = 1;
    film.sum = {glm::vec4(1.0f, 1.0f, 1.0f, 1.0f), glm::vec4(0.0f)};
    film.sumSq = {glm::vec4(1.0f), glm::vec4(0.0f)};
    const ImageRGB var = FilmVarianceOfMean(film);
    EXPECT_TRUE(std::isinf(var.rgb[0]));
    EXPECT_TRUE(std::isinf(var.rgb[3]));
    EXPECT_FLOAT_EQ(FilmMean(film).rgb[3], 0.0f);
}

}  // namespace
}  // namespace aperture
