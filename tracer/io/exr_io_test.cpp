#include "tracer/io/exr_io.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

#include "tracer/io/atomic_file.h"
#include "tracer/io/test_temp_dir.h"

namespace aperture {
namespace {

class Exr : public TempDirTest {};

ImageRGB RandomImage(int w, int h, uint32_t seed) {
    ImageRGB img = MakeImageRGB(w, h);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> mant(0.0f, 1.0f);
    std::uniform_int_distribution<int> expo(-40, 40);
    for (float& v : img.rgb)
        v = std::ldexp(mant(rng), expo(rng)) * (rng() & 1 ? -1.0f : 1.0f);
    // Values a lossy or half-float path would change.
    img.rgb[0] = std::numeric_limits<float>::denorm_min();
    img.rgb[1] = -0.0f;
    img.rgb[2] = std::numeric_limits<float>::infinity();
    img.rgb[3] = 65504.0f * 3.0f;
    img.rgb[4] = 1.0f + std::numeric_limits<float>::epsilon();
    return img;
}

bool BitEqual(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST_F(Exr, RoundTripIsBitExactWithVarianceAndMetadata) {
    const ImageRGB radiance = RandomImage(7, 5, 1);
    const ImageRGB variance = RandomImage(7, 5, 2);
    const ExrMetadata metadata = {{"aperture/spp", "4096"},
                                  {"aperture/scene", "scenes/cornell box.txt"},
                                  {"aperture/empty", ""},
                                  {"aperture/odd", "line1\nline2 \"q\" \xc3\xa9"}};
    const std::string path = Path("img.exr");
    WriteExr(path, radiance, &variance, metadata);

    const ExrImage back = ReadExr(path);
    EXPECT_EQ(back.radiance.width, 7);
    EXPECT_EQ(back.radiance.height, 5);
    EXPECT_TRUE(BitEqual(back.radiance.rgb, radiance.rgb));
    ASSERT_TRUE(back.variance.has_value());
    EXPECT_EQ(back.variance->width, 7);
    EXPECT_EQ(back.variance->height, 5);
    EXPECT_TRUE(BitEqual(back.variance->rgb, variance.rgb));

    ExrMetadata expected = metadata;
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(back.metadata, expected);
    EXPECT_EQ(CountEntries(), 1) << "temporary left behind";
}

TEST_F(Exr, WithoutVarianceHasOnlyRgb) {
    const ImageRGB radiance = RandomImage(3, 4, 3);
    const std::string path = Path("img.exr");
    WriteExr(path, radiance, nullptr, {});
    const ExrImage back = ReadExr(path);
    EXPECT_TRUE(BitEqual(back.radiance.rgb, radiance.rgb));
    EXPECT_FALSE(back.variance.has_value());
    EXPECT_TRUE(back.metadata.empty());
}

// Checks the file itself with OpenEXR, not through ReadExr, so a mistake made the same
// way on both sides (a flip, a channel swap, half floats) cannot hide.
TEST_F(Exr, FileLayoutIsFloatZipTopRowFirst) {
    ImageRGB radiance = MakeImageRGB(4, 3);
    radiance.Pixel(0, 0)[0] = 1.0f;  // top-left red
    radiance.Pixel(3, 2)[2] = 2.0f;  // bottom-right blue
    ImageRGB variance = MakeImageRGB(4, 3);
    variance.Pixel(1, 0)[1] = 0.25f;
    const std::string path = Path("img.exr");
    WriteExr(path, radiance, &variance, {{"k", "v"}});

    Imf::InputFile file(path.c_str());
    const Imf::Header& h = file.header();
    EXPECT_EQ(h.compression(), Imf::ZIP_COMPRESSION);
    std::vector<std::string> names;
    for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
        names.push_back(it.name());
        EXPECT_EQ(it.channel().type, Imf::FLOAT) << it.name();
    }
    EXPECT_EQ(names,
              (std::vector<std::string>{"B", "G", "R", "variance.B", "variance.G", "variance.R"}));
    std::set<std::string> layers;
    h.channels().layers(layers);
    EXPECT_EQ(layers, std::set<std::string>{"variance"});

    std::vector<float> r(12), vg(12), b(12);
    Imf::FrameBuffer fb;
    fb.insert("R", Imf::Slice(Imf::FLOAT, (char*)r.data(), sizeof(float), 4 * sizeof(float)));
    fb.insert("B", Imf::Slice(Imf::FLOAT, (char*)b.data(), sizeof(float), 4 * sizeof(float)));
    fb.insert("variance.G",
              Imf::Slice(Imf::FLOAT, (char*)vg.data(), sizeof(float), 4 * sizeof(float)));
    file.setFrameBuffer(fb);
    file.readPixels(0, 2);
    EXPECT_EQ(r[0], 1.0f);
    EXPECT_EQ(b[11], 2.0f);
    EXPECT_EQ(vg[1], 0.25f);
    EXPECT_EQ(std::count(r.begin(), r.end(), 0.0f), 11);
}

TEST_F(Exr, ReadsNonZeroDataWindow) {
    // The writer of another tool may put the data window anywhere; check the offset maths.
    const std::string path = Path("offset.exr");
    {
        Imf::Header header(Imath::Box2i({0, 0}, {9, 9}), Imath::Box2i({2, 3}, {4, 4}));
        for (const char* c : {"R", "G", "B"})
            header.channels().insert(c, Imf::Channel(Imf::FLOAT));
        std::vector<float> px(3 * 2 * 3);
        for (size_t i = 0; i < px.size(); ++i)
            px[i] = static_cast<float>(i);
        Imf::FrameBuffer fb;
        const size_t xs = 3 * sizeof(float), ys = xs * 3;
        for (int c = 0; c < 3; ++c)
            fb.insert(std::string(1, "RGB"[c]),
                      Imf::Slice::Make(Imf::FLOAT, px.data() + c, header.dataWindow(), xs, ys));
        Imf::OutputFile out(path.c_str(), header);
        out.setFrameBuffer(fb);
        out.writePixels(2);
    }
    const ExrImage back = ReadExr(path);
    ASSERT_EQ(back.radiance.width, 3);
    ASSERT_EQ(back.radiance.height, 2);
    for (size_t i = 0; i < back.radiance.rgb.size(); ++i)
        EXPECT_EQ(back.radiance.rgb[i], static_cast<float>(i));
}

TEST_F(Exr, BadInputsThrowAndLeaveNoFile) {
    const std::string path = Path("img.exr");
    ImageRGB radiance = RandomImage(4, 4, 4);
    ImageRGB smaller = RandomImage(2, 4, 5);
    EXPECT_THROW(WriteExr(path, radiance, &smaller, {}), std::runtime_error);
    EXPECT_THROW(WriteExr(path, radiance, nullptr, {{"compression", "none"}}), std::runtime_error);
    EXPECT_THROW(WriteExr(path, radiance, nullptr, {{"a", "1"}, {"a", "2"}}), std::runtime_error);
    EXPECT_THROW(WriteExr(path, radiance, nullptr, {{"", "1"}}), std::runtime_error);
    ImageRGB truncated = radiance;
    truncated.rgb.pop_back();
    EXPECT_THROW(WriteExr(path, truncated, nullptr, {}), std::runtime_error);
    EXPECT_THROW(WriteExr(path, ImageRGB{}, nullptr, {}), std::runtime_error);
    EXPECT_EQ(CountEntries(), 0);
}

TEST_F(Exr, ReadErrorsNameThePath) {
    const std::string missing = Path("missing.exr");
    try {
        ReadExr(missing);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    }
    const std::string garbage = Path("garbage.exr");
    WriteFileAtomically(garbage, [](const std::string& tmp) {
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        std::fputs("not an exr file at all", f);
        std::fclose(f);
    });
    try {
        ReadExr(garbage);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(garbage), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace aperture
