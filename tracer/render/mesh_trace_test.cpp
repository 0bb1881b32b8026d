// The GLSL traversal (lib/bvh.glsl, lib/triangle.glsl) on the default device through a test
// kernel: closed meshes leak no rays aimed at their vertices and edges, hits equal the host
// reference, any-hit queries agree, and shading normals interpolate the file's normals.
#include <gtest/gtest.h>

#include <random>

#include "shaders/mesh_trace_test_spv.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/testing/mesh_test_util.h"
#include "tracer/testing/test_scenes.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/compute_pipeline.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

struct GpuHit {
    float t;
    uint32_t shape;
    uint32_t triangle;
    glm::vec3 ng, ns;
};

template <typename T>
vk::Buffer Upload(const std::vector<T>& v) {
    return vk::CreateDeviceBuffer(vk::DefaultContext(), v.data(), v.size() * sizeof(T), kStorage);
}

// Traces rays (origin, direction pairs) through `scene` with the shipped GLSL.
std::vector<GpuHit> TraceOnGpu(const GpuSceneData& scene, const std::vector<glm::vec4>& rays,
                               bool anyHit, float tMax = 3e38f) {
    vk::ComputePipeline pipeline(
        vk::DefaultContext(),
        std::span<const uint32_t>(kMeshTraceTestSpv, sizeof(kMeshTraceTestSpv) / 4), 8u, 32u);
    const uint32_t count = uint32_t(rays.size() / 2);
    // The GPU scene's world is shifted to put the camera at (0, 0, 0): shift the origins too.
    std::vector<glm::vec4> shifted = rays;
    for (uint32_t i = 0; i < count; ++i) {
        shifted[2 * i] =
            glm::vec4(glm::vec3(glm::dvec3(rays[2 * i]) - scene.origin), rays[2 * i].w);
    }
    vk::Buffer b[8] = {
        Upload(scene.shapes),
        Upload(scene.topNodes),
        Upload(scene.topShapes),
        Upload(scene.meshes->nodes),
        Upload(scene.meshes->triangles),
        Upload(scene.meshes->normals),
        Upload(shifted),
        vk::Buffer(vk::DefaultContext(), count * 48, kStorage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   vk::MemoryKind::Device)};
    VkBuffer handles[8];
    for (int i = 0; i < 8; ++i)
        handles[i] = b[i].Handle();
    pipeline.BindBuffers(handles);
    struct {
        glm::uvec4 info;
        glm::vec4 limits;
    } pc{glm::uvec4(count, anyHit ? 1u : 0u, 0u, 0u), glm::vec4(tMax, 0, 0, 0)};
    vk::DefaultContext().Submit(
        [&](VkCommandBuffer cmd) { pipeline.Dispatch(cmd, &pc, (count + 63) / 64, 1); });
    std::vector<glm::vec4> out(size_t(count) * 3);
    vk::DownloadBuffer(vk::DefaultContext(), b[7], out.data(), out.size() * 16);
    std::vector<GpuHit> hits;
    for (uint32_t i = 0; i < count; ++i) {
        hits.push_back({out[3 * i].x, uint32_t(out[3 * i].y), uint32_t(out[3 * i].z),
                        glm::vec3(out[3 * i + 1]), glm::vec3(out[3 * i + 2])});
    }
    return hits;
}

std::string OneMeshScene(const std::string& obj, const std::string& rotat,
                         const std::string& scale) {
    return MaterialBlock(0, "0.5 0.5 0.5", 0, 0, 0, 0) + CameraBlock(8, 30, "0 0 10", "0 0 -1") +
           ObjectBlock(0, obj, 0, "0.3 -0.2 0.1", rotat, scale);
}

TEST(MeshTrace, ClosedMeshesLeakNoRaysAtVerticesAndEdgesOnTheGpu) {
    const BumpySphereOptions options{
        .rings = 20, .segments = 40, .bump = 0.15f, .jitter = 0.3f, .seed = 5};
    const TriangleMesh m = MakeBumpySphere(options);
    const std::string obj = testing::WriteBumpySphereObj("leak.obj", options);
    const Scene scene = testing::ParseMeshScene(OneMeshScene(obj, "17 -33 71", "2 3 1.5"));
    const GpuSceneData data = BuildGpuScene(scene, 0);
    const glm::mat4 toWorld = ObjectToWorld(scene.objects[0].frames[0]);
    // World-space targets: every vertex and every edge midpoint, from three interior points.
    std::vector<glm::vec3> targets;
    for (const glm::vec3& p : m.positions)
        targets.push_back(glm::vec3(toWorld * glm::vec4(p, 1.0f)));
    for (const glm::uvec3& t : m.triangles)
        for (int k = 0; k < 3; ++k)
            targets.push_back(glm::vec3(
                toWorld *
                glm::vec4(0.5f * (m.positions[t[k]] + m.positions[t[(k + 1) % 3]]), 1.0f)));
    std::vector<glm::vec4> rays;
    for (const glm::vec3 o : {glm::vec3(0.3f, -0.2f, 0.1f), glm::vec3(0.31f, -0.17f, 0.05f),
                              glm::vec3(0.5f, 0.0f, 0.2f)}) {
        for (const glm::vec3& target : targets) {
            rays.push_back(glm::vec4(o, 0.0f));
            rays.push_back(glm::vec4(target - o, 0.0f));
        }
    }
    for (bool anyHit : {false, true}) {
        const std::vector<GpuHit> hits = TraceOnGpu(data, rays, anyHit);
        int misses = 0;
        for (const GpuHit& h : hits)
            misses += !(h.t < 3e38f);
        EXPECT_EQ(misses, 0) << "of " << hits.size() << " rays" << (anyHit ? " (any-hit)" : "");
    }
}

TEST(MeshTrace, GpuHitsEqualTheHostReference) {
    const TriangleMesh m =
        MakeBumpySphere({.rings = 16, .segments = 32, .bump = 0.3f, .jitter = 0.2f});
    const std::string obj = testing::WriteBumpySphereObj(
        "reference.obj", {.rings = 16, .segments = 32, .bump = 0.3f, .jitter = 0.2f});
    // A mesh instance beside an analytic sphere and cube: the top level must order them right.
    const std::string text = OneMeshScene(obj, "0 30 0", "2 2 2") +
                             ObjectBlock(1, "sphere", 0, "1.5 0 0", "0 0 0", "1 1 1") +
                             ObjectBlock(2, "cube", 0, "-1 0.5 0.5", "0 0 20", "0.5 0.5 0.5");
    const GpuSceneData data = BuildGpuScene(testing::ParseMeshScene(text), 0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<glm::vec4> rays;
    for (int i = 0; i < 4000; ++i) {
        rays.push_back(glm::vec4(u(rng) * 2.2f, u(rng) * 1.5f, 5.0f, 0.0f));
        rays.push_back(glm::vec4(u(rng) * 0.5f, u(rng) * 0.5f, -1.0f, 0.0f));
    }
    const std::vector<GpuHit> hits = TraceOnGpu(data, rays, false);
    // Host: brute force over the mesh in object space (world t is preserved) and the
    // analytic shapes from the GPU's shape rows.
    const glm::mat4 toWorld = ObjectToWorld(testing::ParseMeshScene(text).objects[0].frames[0]);
    const glm::mat4 toObject = glm::inverse(toWorld);
    int meshHits = 0, otherHits = 0;
    for (size_t i = 0; i < hits.size(); ++i) {
        const glm::vec3 o(rays[2 * i]), d(rays[2 * i + 1]);
        const glm::vec3 oo(toObject * glm::vec4(o, 1.0f)), od(glm::mat3(toObject) * d);
        float tMesh = 3e38f;
        for (const glm::uvec3& t : m.triangles) {
            TriangleHit h;
            if (IntersectTriangle(oo, od, m.positions[t.x], m.positions[t.y], m.positions[t.z],
                                  tMesh, &h))
                tMesh = h.t;
        }
        if (hits[i].shape == 0 && hits[i].t < 3e38f) {
            ++meshHits;
            EXPECT_NEAR(hits[i].t, tMesh, 2e-5f * tMesh) << "ray " << i;
        } else {
            EXPECT_GE(tMesh, hits[i].t * (1.0f - 2e-5f))
                << "ray " << i << " missed a nearer mesh hit";
            otherHits += hits[i].t < 3e38f;
        }
    }
    EXPECT_GT(meshHits, 400);  // the comparisons are not vacuous
    EXPECT_GT(otherHits, 100);
}

TEST(MeshTrace, ShadingNormalsInterpolateTheFileAndOrientTheGeometricNormal) {
    // One triangle wound clockwise seen from +z, with file normals tilted towards +x and +y.
    const std::string obj = testing::WriteTestFile(
        "tilted.obj",
        "v -1 -1 0\nv -1 1 0\nv 1 -1 0\nvn 1 0 1\nvn 0 1 1\nvn 0 0 1\nf 1//3 2//1 3//2\n");
    const GpuSceneData data =
        BuildGpuScene(testing::ParseMeshScene(OneMeshScene(obj, "0 0 0", "1 1 1")), 0);
    const std::vector<glm::vec4> rays = {glm::vec4(-0.2f, -0.5f, 5.0f, 0.0f),
                                         glm::vec4(0, 0, -1, 0)};
    const GpuHit h = TraceOnGpu(data, rays, false)[0];
    ASSERT_NEAR(h.t, 4.9f, 1e-5f);  // the mesh sits at z = 0.1
    // The winding says -z; the file's normals say +z, and win.
    EXPECT_NEAR(h.ng.z, 1.0f, 1e-6f);
    // Barycentrics at (0.1, -0.5) in object space (TRANS 0.3 -0.2 0.1 moves the mesh).
    const glm::vec2 p(-0.2f - 0.3f, -0.5f + 0.2f);
    const float b1 = (p.y + 1.0f) / 2.0f, b2 = (p.x + 1.0f) / 2.0f, b0 = 1.0f - b1 - b2;
    const glm::vec3 expected =
        glm::normalize(b0 * glm::vec3(0, 0, 1) + b1 * glm::normalize(glm::vec3(1, 0, 1)) +
                       b2 * glm::normalize(glm::vec3(0, 1, 1)));
    EXPECT_NEAR(glm::length(h.ns - expected), 0.0f, 1e-5f)
        << h.ns.x << " " << h.ns.y << " " << h.ns.z;
}

}  // namespace
}  // namespace aperture
