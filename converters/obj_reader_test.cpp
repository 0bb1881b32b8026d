#include "converters/obj_reader.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace aperture {
namespace {

TEST(ObjReader, FansPolygonsAndResolvesNegativeIndices) {
    const ObjMesh m = ParseObj(
        "# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
        "f 1//1 2//1 3//1 4//1\nf -4 -3 -2\n",
        "q.obj");
    ASSERT_EQ(m.positions.size(), 4u);
    ASSERT_EQ(m.triangles.size(), 3u);
    EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
    EXPECT_EQ(m.triangles[2], (std::array<int, 3>{0, 1, 2}));
    EXPECT_EQ(m.positions[2], glm::vec3(1, 1, 0));
}

TEST(ObjReader, ErrorsNameTheLine) {
    try {
        ParseObj("v 0 0 0\nv 1 0 0\nf 1 2 7\n", "bad.obj");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(),
                     "bad.obj:3: error: vertex reference '7' is out of range (2 vertices so far)");
    }
    EXPECT_THROW(ParseObj("v 0 0 x\n", "b.obj"), std::runtime_error);
    EXPECT_THROW(ParseObj("v 0 0 0\n", "b.obj"), std::runtime_error);  // no faces
}

}  // namespace
}  // namespace aperture
