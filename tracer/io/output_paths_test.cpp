#include "tracer/io/output_paths.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace aperture {
namespace {

TEST(InsertFrameNumber, BeforeTheFileExtension) {
    EXPECT_EQ(InsertFrameNumber("test.bmp", 0), "test.0.bmp");
    EXPECT_EQ(InsertFrameNumber("test.exr", 12), "test.12.exr");
    EXPECT_EQ(InsertFrameNumber("a/b.c/x.exr", 3), "a/b.c/x.3.exr");
    EXPECT_EQ(InsertFrameNumber("/abs/path/render.png", 7), "/abs/path/render.7.png");
    EXPECT_EQ(InsertFrameNumber("archive.tar.gz", 1), "archive.tar.1.gz");
}

TEST(InsertFrameNumber, FolderDotsAndLeadingDotsAreNotExtensions) {
    EXPECT_EQ(InsertFrameNumber("out.d/img", 3), "out.d/img.3");
    EXPECT_EQ(InsertFrameNumber("img", 3), "img.3");
    EXPECT_EQ(InsertFrameNumber(".hidden", 3), ".hidden.3");
    EXPECT_EQ(InsertFrameNumber("dir/.hidden", 3), "dir/.hidden.3");
    EXPECT_EQ(InsertFrameNumber("dir/.hidden.exr", 3), "dir/.hidden.3.exr");
    EXPECT_EQ(InsertFrameNumber("./img.exr", 3), "./img.3.exr");
}

TEST(InsertFrameNumber, RejectsNonFiles) {
    EXPECT_THROW(InsertFrameNumber("", 0), std::runtime_error);
    EXPECT_THROW(InsertFrameNumber("out/", 0), std::runtime_error);
    EXPECT_THROW(InsertFrameNumber("out/..", 0), std::runtime_error);
    EXPECT_THROW(InsertFrameNumber("x.exr", -1), std::runtime_error);
}

TEST(ReplaceExtension, Rules) {
    EXPECT_EQ(ReplaceExtension("a/x.exr", ".png"), "a/x.png");
    EXPECT_EQ(ReplaceExtension("a/x", ".png"), "a/x.png");
    EXPECT_EQ(ReplaceExtension("a.b/x", ".png"), "a.b/x.png");
    EXPECT_EQ(ReplaceExtension(".hidden", ".png"), ".hidden.png");
    EXPECT_EQ(ReplaceExtension("x.3.exr", ".json"), "x.3.json");
    EXPECT_EQ(ReplaceExtension("x.exr", ""), "x");
    EXPECT_THROW(ReplaceExtension("x.exr", "png"), std::runtime_error);
    EXPECT_THROW(ReplaceExtension("x.exr", "."), std::runtime_error);
}

TEST(FileExtension, Rules) {
    EXPECT_EQ(FileExtension("a.b/x.EXR"), ".EXR");
    EXPECT_EQ(FileExtension("a.b/x"), "");
    EXPECT_EQ(FileExtension(".hidden"), "");
}

TEST(FormatFromPath, CaseInsensitive) {
    EXPECT_EQ(FormatFromPath("out/x.exr"), ImageFormat::Exr);
    EXPECT_EQ(FormatFromPath("out/x.EXR"), ImageFormat::Exr);
    EXPECT_EQ(FormatFromPath("x.Png"), ImageFormat::Png);
    EXPECT_EQ(FormatFromPath("x.0.png"), ImageFormat::Png);
}

TEST(FormatFromPath, UnsupportedListsTheChoices) {
    for (const char* bad : {"x.bmp", "x", "x.exr/", ".exr", "dir.png/x", ""}) {
        try {
            FormatFromPath(bad);
            FAIL() << bad;
        } catch (const std::runtime_error& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find(".exr"), std::string::npos) << msg;
            EXPECT_NE(msg.find(".png"), std::string::npos) << msg;
            EXPECT_EQ(msg.rfind(bad, 0), 0u) << "message should start with the path: " << msg;
        }
    }
}

}  // namespace
}  // namespace aperture
