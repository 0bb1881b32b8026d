#include "tracer/io/png_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tracer/io/test_temp_dir.h"

namespace aperture {
namespace {

class Png : public TempDirTest {};

// The decoding half of the sRGB curve, used only to probe the encoder from the other side.
double SrgbToLinear(double e) {
    return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

TEST(LinearToSrgb8, KnownValues) {
    EXPECT_EQ(LinearToSrgb8(0.0f), 0);
    EXPECT_EQ(LinearToSrgb8(1.0f), 255);
    EXPECT_EQ(LinearToSrgb8(0.0031308f), 10);  // 12.92 * 0.0031308 * 255 = 10.31
    EXPECT_EQ(LinearToSrgb8(0.5f), 188);       // 187.52
    EXPECT_EQ(LinearToSrgb8(0.18f), 118);      // 117.65
    EXPECT_EQ(LinearToSrgb8(0.001f), 3);       // linear segment: 3.29
}

TEST(LinearToSrgb8, ClampsAndZeroesNonFinite) {
    EXPECT_EQ(LinearToSrgb8(-1.0f), 0);
    EXPECT_EQ(LinearToSrgb8(-0.0f), 0);
    EXPECT_EQ(LinearToSrgb8(7.0f), 255);
    EXPECT_EQ(LinearToSrgb8(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(LinearToSrgb8(std::numeric_limits<float>::infinity()), 0);
    EXPECT_EQ(LinearToSrgb8(-std::numeric_limits<float>::infinity()), 0);
}

// Float a couple of ulps inside the decoded half-code boundary, so float rounding of the
// boundary itself cannot decide the expected code.
float Inside(double boundary, float towards) {
    return std::nextafter(std::nextafter(static_cast<float>(boundary), towards), towards);
}

// Code k must come out for linear values between the decoded half codes k - 0.5 and
// k + 0.5: this pins the curve and round-to-nearest at all 256 codes.
TEST(LinearToSrgb8, RoundsToNearestAtEveryCode) {
    for (int k = 0; k < 256; ++k) {
        EXPECT_EQ(LinearToSrgb8(static_cast<float>(SrgbToLinear(k / 255.0))), k) << "code " << k;
        if (k > 0) {
            EXPECT_EQ(LinearToSrgb8(Inside(SrgbToLinear((k - 0.5) / 255.0), 2.0f)), k)
                << "low edge of " << k;
        }
        if (k < 255) {
            EXPECT_EQ(LinearToSrgb8(Inside(SrgbToLinear((k + 0.5) / 255.0), -1.0f)), k)
                << "high edge of " << k;
        }
    }
}

TEST_F(Png, RoundTripMatchesLinearToSrgb8) {
    ImageRGB img = MakeImageRGB(5, 3);
    for (size_t i = 0; i < img.rgb.size(); ++i)
        img.rgb[i] = static_cast<float>(i) / 40.0f - 0.1f;
    img.Pixel(4, 2)[1] = std::numeric_limits<float>::quiet_NaN();
    img.Pixel(0, 0)[0] = 1.0f;  // top-left must be the first pixel in the file
    const std::string path = Path("img.png");
    WritePng(path, img);

    int w = 0, h = 0;
    const std::vector<uint8_t> px = ReadPngRgb8(path, &w, &h);
    ASSERT_EQ(w, 5);
    ASSERT_EQ(h, 3);
    ASSERT_EQ(px.size(), img.rgb.size());
    for (size_t i = 0; i < px.size(); ++i)
        EXPECT_EQ(px[i], LinearToSrgb8(img.rgb[i])) << i;
    EXPECT_EQ(px[0], 255);
    EXPECT_EQ(px[(2 * 5 + 4) * 3 + 1], 0);
    EXPECT_EQ(CountEntries(), 1) << "temporary left behind";
}

TEST_F(Png, BadInputsThrowNamingThePath) {
    const std::string path = Path("img.png");
    ImageRGB bad = MakeImageRGB(2, 2);
    bad.rgb.pop_back();
    try {
        WritePng(path, bad);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_EQ(CountEntries(), 0);
    int w, h;
    EXPECT_THROW(ReadPngRgb8(Path("missing.png"), &w, &h), std::runtime_error);
}

}  // namespace
}  // namespace aperture
