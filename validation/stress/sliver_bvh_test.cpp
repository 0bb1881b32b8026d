// The sliver box of scenes/stress/meshes/ on the host side, with the BVH builder and the
// reference traversal and ray/triangle test (tracer/scene/bvh.h, the same operations as the
// GLSL). The builder must take the raw triangles of sliver_box_degenerate.obj, zero-area ones
// included; as the loader delivers the mesh, rays aimed exactly at vertices and edge midpoints
// (validation-methods.md T8) must never miss the closed box, and the barycentric hit point
// must lie on it (t itself is off by up to 1e-3 on 1e6:1 slivers; the test prints it).
//
// Measured here too: fed zero-area triangles directly, the watertight test can report hits
// on them at a t of rounding noise (a ray along the line they collapse to gives edge
// functions of noise and a det of noise), nearer than the true surface. The OBJ loader's
// zero-area filter is what keeps them off the GPU; the last test guards that contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <glm/glm.hpp>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "tracer/scene/bvh.h"
#include "tracer/scene/obj_loader.h"

namespace aperture::validation {
namespace {

const std::string kMeshDir = APERTURE_SOURCE_DIR "/scenes/stress/meshes";

// "v x y z" and "f a b c" only (what make_stress_scenes.py writes), nothing filtered.
struct RawMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
};

RawMesh ReadRawObj(const std::string& path) {
    RawMesh m;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string key;
        s >> key;
        if (key == "v") {
            glm::vec3 p;
            s >> p.x >> p.y >> p.z;
            m.positions.push_back(p);
        } else if (key == "f") {
            glm::uvec3 t;
            s >> t.x >> t.y >> t.z;
            m.triangles.push_back(t - glm::uvec3(1));
        }
    }
    return m;
}

// The OBJ loader's criterion (obj_loader.cpp): zero area in double.
bool ZeroArea(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const glm::dvec3 n = glm::cross(b - a, c - a);
    return !(glm::dot(n, n) > 1e-24 * glm::dot(b - a, b - a) * glm::dot(c - a, c - a));
}

class SliverBvh : public ::testing::Test {
protected:
    void SetUp() override {
        mesh_ = ReadRawObj(kMeshDir + "/sliver_box_degenerate.obj");
        ASSERT_GT(mesh_.triangles.size(), 576u);
        std::vector<Bounds3> bounds;
        for (const glm::uvec3& t : mesh_.triangles) {
            Bounds3 b;
            for (int k = 0; k < 3; ++k)
                b.Extend(mesh_.positions[t[k]]);
            bounds.push_back(b);
            zeroArea_.push_back(
                ZeroArea(mesh_.positions[t.x], mesh_.positions[t.y], mesh_.positions[t.z]));
        }
        bvh_ = BuildBvh(bounds);
        bounds_ = bounds;
        // Aim points: every vertex (sliver tips 1e-6 off a diagonal among them) and every
        // edge midpoint, where the watertight test must share rays between neighbours.
        aims_ = mesh_.positions;
        for (const glm::uvec3& t : mesh_.triangles)
            for (int k = 0; k < 3; ++k)
                aims_.push_back(0.5f * (mesh_.positions[t[k]] + mesh_.positions[t[(k + 1) % 3]]));
    }

    RawMesh mesh_;
    std::vector<bool> zeroArea_;
    std::vector<Bounds3> bounds_;
    std::vector<glm::vec3> aims_;
    Bvh bvh_;
    // Inside the box, off every symmetry plane.
    const glm::vec3 origins_[3] = {glm::vec3(0.0f), glm::vec3(0.1f, -0.2f, 0.3f),
                                   glm::vec3(-0.37f, 0.41f, -0.05f)};
};

TEST_F(SliverBvh, BuildsOverZeroAreaTrianglesWithEveryTriangleInOneLeaf) {
    const size_t zero = size_t(std::count(zeroArea_.begin(), zeroArea_.end(), true));
    EXPECT_EQ(zero, 72u);  // make_stress_scenes.py's count
    std::vector<uint32_t> sorted = bvh_.primitives;
    std::sort(sorted.begin(), sorted.end());
    std::vector<uint32_t> all(mesh_.triangles.size());
    std::iota(all.begin(), all.end(), 0u);
    EXPECT_EQ(sorted, all);
    EXPECT_LE(bvh_.depth, kBvhMaxDepth);
    for (const BvhNode& n : bvh_.nodes)
        for (uint32_t i = n.offset; n.count > 0 && i < n.offset + n.count; ++i)
            EXPECT_TRUE(n.bounds.Contains(bounds_[bvh_.primitives[i]]));
}

// Nearest hit of (o, d) among `triangles` of `positions` through a BVH over them.
float Trace(const Bvh& bvh, const std::vector<glm::vec3>& positions,
            const std::vector<glm::uvec3>& triangles, glm::vec3 o, glm::vec3 d, uint32_t* nearest) {
    return TraverseBvh(bvh, o, d, 1e30f, [&](uint32_t p, float tMax) {
        const glm::uvec3 tri = triangles[p];
        TriangleHit h;
        if (!IntersectTriangle(o, d, positions[tri.x], positions[tri.y], positions[tri.z], tMax,
                               &h))
            return tMax;
        *nearest = p;
        return h.t;
    });
}

TEST_F(SliverBvh, RaysAtVerticesAndEdgeMidpointsNeverMissTheLoadedBox) {
    std::vector<std::string> warnings;
    const TriangleMesh loaded = LoadObj(kMeshDir + "/sliver_box_degenerate.obj", &warnings);
    std::vector<Bounds3> bounds;
    for (const glm::uvec3& t : loaded.triangles) {
        Bounds3 b;
        for (int k = 0; k < 3; ++k)
            b.Extend(loaded.positions[t[k]]);
        bounds.push_back(b);
    }
    const Bvh bvh = BuildBvh(bounds);
    size_t rays = 0, misses = 0, offBox = 0;
    double worstT = 0.0;  // relative error of t, measured (slivers make it large)
    for (glm::vec3 o : origins_) {
        for (glm::vec3 aim : aims_) {
            const glm::vec3 d = glm::normalize(aim - o);
            uint32_t nearest = 0;
            const float t = Trace(bvh, loaded.positions, loaded.triangles, o, d, &nearest);
            ++rays;
            if (!(t < 1e30f)) {
                ++misses;
                continue;
            }
            // The hit point as the tracer takes it (TriangleHitPoint): from the barycentrics,
            // which stay in the triangle's plane whatever their error, so on the box.
            const glm::uvec3 tri = loaded.triangles[nearest];
            const glm::vec3 v0 = loaded.positions[tri.x], v1 = loaded.positions[tri.y],
                            v2 = loaded.positions[tri.z];
            TriangleHit h;
            ASSERT_TRUE(IntersectTriangle(o, d, v0, v1, v2, 1e30f, &h));
            const glm::vec3 p = glm::abs((1.0f - h.b1 - h.b2) * v0 + h.b1 * v1 + h.b2 * v2);
            offBox += std::abs(std::max(std::max(p.x, p.y), p.z) - 0.5f) > 1e-6f;
            // The exact distance to the box along the ray, in double.
            double tExact = 1e300;
            for (int k = 0; k < 3; ++k)
                if (d[k] != 0.0f)
                    tExact = std::min(tExact,
                                      ((d[k] > 0.0f ? 0.5 : -0.5) - double(o[k])) / double(d[k]));
            worstT = std::max(worstT, std::abs(double(t) - tExact) / tExact);
        }
    }
    std::printf(
        "%zu rays at vertices and edge midpoints: %zu misses, %zu hit points off the box; "
        "worst relative error of t %.2g (why hit points come from barycentrics)\n",
        rays, misses, offBox, worstT);
    EXPECT_EQ(misses, 0u) << "of " << rays << " rays";
    EXPECT_EQ(offBox, 0u) << "of " << rays << " rays";
    EXPECT_GT(rays, 6000u);
}

TEST_F(SliverBvh, EveryZeroAreaTriangleTheTestWouldHitIsOneTheLoaderDrops) {
    // Rays along the lines the zero-area triangles collapse to (through their own vertices
    // and midpoints) against each of them alone: count the spurious hits, then check that
    // not one of those triangles survives loading.
    std::vector<std::string> warnings;
    const TriangleMesh loaded = LoadObj(kMeshDir + "/sliver_box_degenerate.obj", &warnings);
    std::vector<std::array<glm::vec3, 3>> kept;
    for (const glm::uvec3& t : loaded.triangles)
        kept.push_back({loaded.positions[t.x], loaded.positions[t.y], loaded.positions[t.z]});
    size_t spurious = 0, spuriousKept = 0;
    std::vector<bool> hitOnce(mesh_.triangles.size(), false);
    for (glm::vec3 o : origins_) {
        for (glm::vec3 aim : aims_) {
            const glm::vec3 d = glm::normalize(aim - o);
            for (size_t k = 0; k < mesh_.triangles.size(); ++k) {
                if (!zeroArea_[k])
                    continue;
                const glm::uvec3 tri = mesh_.triangles[k];
                TriangleHit h;
                if (IntersectTriangle(o, d, mesh_.positions[tri.x], mesh_.positions[tri.y],
                                      mesh_.positions[tri.z], 1e30f, &h)) {
                    ++spurious;
                    hitOnce[k] = true;
                }
            }
        }
    }
    for (size_t k = 0; k < mesh_.triangles.size(); ++k) {
        if (!hitOnce[k])
            continue;
        const std::array<glm::vec3, 3> v = {mesh_.positions[mesh_.triangles[k].x],
                                            mesh_.positions[mesh_.triangles[k].y],
                                            mesh_.positions[mesh_.triangles[k].z]};
        spuriousKept += std::find(kept.begin(), kept.end(), v) != kept.end();
    }
    std::printf(
        "zero-area triangles fed to IntersectTriangle directly: %zu spurious hits on %zu of them; "
        "kept by the loader: %zu\n",
        spurious, size_t(std::count(hitOnce.begin(), hitOnce.end(), true)), spuriousKept);
    EXPECT_EQ(spuriousKept, 0u);
    EXPECT_EQ(loaded.triangles.size() + 72u, mesh_.triangles.size());
}

}  // namespace
}  // namespace aperture::validation
