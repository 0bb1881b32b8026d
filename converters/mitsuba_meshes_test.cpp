#include "converters/mitsuba_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace aperture {
namespace {

// A unit quad in z = 0 facing +z, and a tetrahedron wound outward.
TriangleMesh Quad() {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

TriangleMesh Tetrahedron() {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    return m;
}

TEST(MitsubaMeshes, ClosureFindsOpenClosedAndInward) {
    EXPECT_FALSE(AnalyzeClosure(Quad()).closed);
    const MeshClosure tetra = AnalyzeClosure(Tetrahedron());
    EXPECT_TRUE(tetra.closed);
    EXPECT_TRUE(tetra.outward);
    TriangleMesh inward = Tetrahedron();
    for (glm::uvec3& t : inward.triangles)
        std::swap(t.y, t.z);
    const MeshClosure in = AnalyzeClosure(inward);
    EXPECT_TRUE(in.closed);
    EXPECT_FALSE(in.outward);
    // One face turned over: closed as a surface, but not consistently wound.
    TriangleMesh mixed = Tetrahedron();
    std::swap(mixed.triangles[3].y, mixed.triangles[3].z);
    EXPECT_FALSE(AnalyzeClosure(mixed).closed);
    // Split vertices at a seam (same positions, other indices) are welded.
    TriangleMesh split = Tetrahedron();
    split.positions.push_back(split.positions[3]);
    split.triangles[3].z = 4;
    EXPECT_TRUE(AnalyzeClosure(split).closed);
}

TEST(MitsubaMeshes, BackFacesFaceBackwardsBehindTheMesh) {
    const TriangleMesh quad = Quad();
    const float offset = BackFaceOffset(quad);
    EXPECT_NEAR(offset, 1e-4f * std::sqrt(2.0f), 1e-9f);
    const TriangleMesh back = OffsetBackFaces(quad, offset);
    ASSERT_EQ(back.triangles.size(), 2u);
    for (const glm::uvec3& t : back.triangles) {
        const glm::vec3 a = back.positions[t.x], b = back.positions[t.y], c = back.positions[t.z];
        EXPECT_LT(glm::cross(b - a, c - a).z, 0.0f);  // its front is the quad's back
        for (const glm::vec3& p : {a, b, c})
            EXPECT_NEAR(p.z, -offset, 1e-9f);
    }
    EXPECT_FALSE(back.HasNormals());
}

TEST(MitsubaMeshes, ObjTextKeepsNormalsOnlyWhereEveryCornerHasOne) {
    TriangleMesh quad = Quad();
    quad.normals = {{0, 0, 1}};
    quad.triangleNormals = {{0, 0, 0}, {0, -1, 0}};
    const std::string obj = MeshToObjText(quad, "test");
    EXPECT_EQ(obj.rfind("# test\n", 0), 0u);
    EXPECT_NE(obj.find("vn 0 0 1\n"), std::string::npos);
    EXPECT_NE(obj.find("f 1//1 2//1 3//1\n"), std::string::npos);
    EXPECT_NE(obj.find("f 1 3 4\n"), std::string::npos);
}

}  // namespace
}  // namespace aperture
