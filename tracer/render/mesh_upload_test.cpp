// Host side of meshes on the GPU: instance shapes, the top-level BVH over all shapes, the
// emitter CDF over triangles, shared files, and OBJ errors that name their OBJECT.
#include "tracer/model/mesh_upload.h"

#include <gtest/gtest.h>

#include <bit>

#include "tracer/model/gpu_scene.h"
#include "tracer/testing/mesh_test_util.h"
#include "tracer/testing/test_scenes.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;

uint32_t Bits(float f) {
    return std::bit_cast<uint32_t>(f);
}

TEST(MeshUpload, MeshObjectsBecomeInstancesInTheTopLevelBvh) {
    const std::string cube = testing::WriteCubeObj("cube_a.obj");
    const std::string text = MaterialBlock(0, "0.5 0.5 0.5", 0, 0, 0, 0) +
                             CameraBlock(8, 30, "0 0 10", "0 0 -1") +
                             ObjectBlock(0, "sphere", 0, "3 0 0", "0 0 0", "1 2 1") +
                             ObjectBlock(1, cube, 0, "-2 1 0", "0 45 0", "1 1 3") +
                             ObjectBlock(2, "cube", 0, "0 -4 0", "0 0 0", "10 1 10") +
                             ObjectBlock(3, cube, 0, "0 4 0", "0 0 0", "1 1 1");
    const GpuSceneData data = BuildGpuScene(testing::ParseMeshScene(text), 0);
    ASSERT_EQ(data.shapes.size(), 4u);
    EXPECT_EQ(data.shapes[1].info.x, gpu::kShapeMesh);
    EXPECT_EQ(data.shapes[3].info.x, gpu::kShapeMesh);
    EXPECT_EQ(data.shapes[0].info.x, gpu::kShapeSphere);
    // One file, loaded once: both instances share its triangles and BVH.
    ASSERT_EQ(data.meshes->meshes.size(), 1u);
    EXPECT_EQ(data.meshes->triangles.size(), 12u);
    EXPECT_EQ(data.shapes[1].info.w, data.shapes[3].info.w);
    // Every shape sits in exactly one top-level leaf, whose bounds contain its world bounds.
    std::vector<int> seen(4, 0);
    for (const gpu::GpuBvhNode& n : data.topNodes) {
        const uint32_t count = Bits(n.hi.w), offset = Bits(n.lo.w);
        for (uint32_t k = offset; k < offset + count; ++k) {
            const uint32_t shape = data.topShapes.at(k);
            ++seen.at(shape);
            // The mesh at TRANS -2 1 0, SCALE 1 1 3, 45 degrees about y: x from -2 - (0.5 + 1.5)
            // cos45.
            if (shape == 1) {
                EXPECT_LE(n.lo.x, -2.0f - 2.0f * 0.70710678f + 1e-5f);
            }
            if (shape == 0) {
                EXPECT_LE(n.lo.y, -1.0f + 1e-5f);  // the ellipsoid's exact half height
            }
        }
    }
    EXPECT_EQ(seen, std::vector<int>(4, 1));
}

TEST(MeshUpload, MeshTrianglesFollowTheirBvhLeaves) {
    MeshGeometry g;
    const TriangleMesh m =
        MakeBumpySphere({.rings = 12, .segments = 24, .jitter = 0.2f, .normals = true});
    AppendMesh(MakeBumpySphere({.rings = 3, .segments = 3}), "first", g);  // offsets must shift
    const uint32_t index = AppendMesh(m, "second", g);
    const MeshGeometry::Mesh& mesh = g.meshes[index];
    EXPECT_EQ(mesh.triangleCount, m.triangles.size());
    EXPECT_EQ(g.normals.size(), m.triangles.size());  // only the second mesh has normals
    std::vector<uint32_t> stack = {mesh.rootNode};
    size_t covered = 0;
    while (!stack.empty()) {
        const gpu::GpuBvhNode n = g.nodes.at(stack.back());
        stack.pop_back();
        const uint32_t offset = Bits(n.lo.w), count = Bits(n.hi.w);
        if (count == 0) {
            stack.push_back(offset);
            stack.push_back(offset + 1);
            continue;
        }
        for (uint32_t t = offset; t < offset + count; ++t) {
            ASSERT_GE(t, mesh.firstTriangle);
            ASSERT_LT(t, mesh.firstTriangle + mesh.triangleCount);
            for (const glm::vec4& v : {g.triangles[t].v0, g.triangles[t].v1, g.triangles[t].v2}) {
                EXPECT_TRUE(glm::all(glm::lessThanEqual(glm::vec3(n.lo), glm::vec3(v))));
                EXPECT_TRUE(glm::all(glm::greaterThanEqual(glm::vec3(n.hi), glm::vec3(v))));
            }
            EXPECT_GT(Bits(g.triangles[t].v0.w), 0u);  // has shading normals
            ++covered;
        }
    }
    EXPECT_EQ(covered, m.triangles.size());
}

TEST(MeshUpload, EmissiveMeshesGetACdfOverWorldAreas) {
    const std::string obj =
        testing::WriteBumpySphereObj("lamp.obj", {.rings = 6, .segments = 10, .jitter = 0.3f});
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 2) +
                             CameraBlock(8, 30, "0 0 10", "0 0 -1") +
                             ObjectBlock(0, "cube", 0, "5 0 0", "0 0 0", "1 1 1") +
                             ObjectBlock(1, obj, 0, "0 0 0", "10 20 30", "1 3 2");
    const GpuSceneData data = BuildGpuScene(testing::ParseMeshScene(text), 0);
    ASSERT_EQ(data.emitters.size(), 2u);
    const gpu::GpuEmitter& em = data.emitters[1];
    EXPECT_EQ(em.info.y, gpu::kShapeMesh);
    const uint32_t first = Bits(em.faceCdf0.x), count = em.info.w;
    ASSERT_EQ(count, 2u * 10u * 5u);
    ASSERT_EQ(data.emitterCdf.size(), size_t(first + count));
    // World areas under the non-uniform scale, in the GPU's triangle order.
    const glm::mat3 linear(ObjectToWorld(testing::ParseMeshScene(text).objects[1].frames[0]));
    double total = 0.0;
    std::vector<double> areas;
    for (uint32_t i = 0; i < count; ++i) {
        const gpu::GpuTriangle& t = data.meshes->triangles[em.info.z + i];
        areas.push_back(0.5 * glm::length(glm::cross(linear * glm::vec3(t.v1 - t.v0),
                                                     linear * glm::vec3(t.v2 - t.v0))));
        total += areas.back();
    }
    EXPECT_NEAR(em.faceCdf1.z, total, 1e-4 * total);
    double running = 0.0;
    for (uint32_t i = 0; i < count; ++i) {
        running += areas[i];
        EXPECT_NEAR(data.emitterCdf[first + i], running / total, 1e-6);
    }
    EXPECT_EQ(data.emitterCdf.back(), 1.0f);
    // Power = area x luminance: the cube's 6 against the mesh's total.
    EXPECT_NEAR(em.faceCdf1.w, total / (total + 6.0), 1e-5);
}

TEST(MeshUpload, ObjErrorsNameTheObjectThatReferencedTheFile) {
    const std::string obj =
        testing::WriteTestFile("broken.obj", "v 0 0 0\nv 1 0 0\nv 0 1.5.5 0\nf 1 2 3\n");
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 0) +
                             CameraBlock(8, 30, "0 0 10", "0 0 -1") +
                             ObjectBlock(0, obj, 0, "0 0 0", "0 0 0", "1 1 1");
    const Scene scene = testing::ParseMeshScene(text);
    try {
        LoadSceneMeshes(scene);
        FAIL() << "a malformed OBJ loaded";
    } catch (const SceneError& e) {
        const std::string path = (testing::MeshTestDir() / obj).lexically_normal().generic_string();
        EXPECT_EQ(std::string(e.what()),
                  path + ":3:5: error: malformed number '1.5.5' in vertex\n" +
                      "test.txt:" + std::to_string(scene.objects[0].loc.line) +
                      ":1: note: in the OBJ file of OBJECT 0");
    }
}

TEST(MeshUpload, ObjWarningsReachTheSceneWithTheirObject) {
    const std::string obj =
        testing::WriteTestFile("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1 2\n");
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 0) +
                             CameraBlock(8, 30, "0 0 10", "0 0 -1") +
                             ObjectBlock(0, "cube", 0, "0 0 0", "0 0 0", "1 1 1") +
                             ObjectBlock(1, obj, 0, "0 0 0", "0 0 0", "1 1 1");
    const auto meshes = LoadSceneMeshes(testing::ParseMeshScene(text));
    ASSERT_EQ(meshes->warnings.size(), 1u);
    EXPECT_NE(meshes->warnings[0].find(":5:1: warning: 1 line or point element ignored"),
              std::string::npos);
    EXPECT_NE(meshes->warnings[0].find("note: in the OBJ file of OBJECT 1"), std::string::npos);
    EXPECT_THROW(LoadSceneMeshes(testing::ParseMeshScene(text), {.strict = true}), SceneError);
}

}  // namespace
}  // namespace aperture
