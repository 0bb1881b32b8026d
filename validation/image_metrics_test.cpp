// Metrics on images small enough to work out by hand.
#include "validation/image_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace aperture::validation {
namespace {

TEST(ImageMetrics, HandComputedValues) {
    // Two pixels: reference (1, 0, 2 | 0.5, 0.5, 0.5), test (1.5, 0, 1 | 0.5, 0.25, 0.5).
    ImageRGB ref{2, 1, {1.0f, 0.0f, 2.0f, 0.5f, 0.5f, 0.5f}};
    ImageRGB test{2, 1, {1.5f, 0.0f, 1.0f, 0.5f, 0.25f, 0.5f}};
    const ImageMetrics m = ComputeMetrics(test, ref);
    EXPECT_EQ(m.values, 6u);
    EXPECT_NEAR(m.mse, (0.25 + 1.0 + 0.0625) / 6.0, 1e-9);
    EXPECT_NEAR(m.rmse, std::sqrt(m.mse), 1e-12);
    EXPECT_NEAR(m.relMse, (0.25 / 1.01 + 1.0 / 4.01 + 0.0625 / 0.26) / 6.0, 1e-9);
    EXPECT_NEAR(m.smape, (0.5 / 2.51 + 1.0 / 3.01 + 0.25 / 0.76) / 6.0, 1e-9);
    EXPECT_NEAR(m.mape, (0.5 / 1.01 + 1.0 / 2.01 + 0.25 / 0.51) / 6.0, 1e-9);
}

TEST(ImageMetrics, IdenticalImagesHaveNoError) {
    ImageRGB a{1, 1, {0.2f, 3.0f, 0.0f}};
    const ImageMetrics m = ComputeMetrics(a, a);
    EXPECT_EQ(m.mse, 0.0);
    EXPECT_EQ(m.smape, 0.0);
    EXPECT_EQ(m.mape, 0.0);
}

TEST(ImageMetrics, NonFiniteValuesAreCountedAndExcluded) {
    ImageRGB ref{1, 1, {1.0f, 1.0f, 1.0f}};
    ImageRGB test{1, 1, {NAN, INFINITY, 2.0f}};
    const ImageMetrics m = ComputeMetrics(test, ref);
    EXPECT_EQ(m.nonFinite, 2u);
    EXPECT_EQ(m.values, 1u);
    EXPECT_NEAR(m.mse, 1.0, 1e-12);
}

TEST(ImageMetrics, SizeMismatchThrows) {
    EXPECT_THROW(ComputeMetrics(MakeImageRGB(2, 2), MakeImageRGB(2, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace aperture::validation
