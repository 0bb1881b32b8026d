// BVH invariants (every primitive in exactly one leaf, parents bound children), the reference
// traversal against brute force, and watertightness of the triangle test on closed meshes.
#include "tracer/scene/bvh.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <random>

#include "tracer/testing/mesh_generator.h"

namespace aperture {
namespace {

std::vector<Bounds3> TriangleBounds(const TriangleMesh& m) {
    std::vector<Bounds3> b(m.triangles.size());
    for (size_t i = 0; i < m.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k)
            b[i].Extend(m.positions[m.triangles[i][k]]);
    return b;
}

// A soup of random triangles of mixed sizes, some overlapping, some long and thin.
TriangleMesh RandomSoup(size_t count, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    TriangleMesh m;
    for (size_t i = 0; i < count; ++i) {
        const glm::vec3 c(u(rng) * 4, u(rng) * 4, u(rng) * 4);
        const float size = (i % 7 == 0) ? 2.0f : 0.1f;
        for (int k = 0; k < 3; ++k)
            m.positions.push_back(c + size * glm::vec3(u(rng), u(rng), u(rng)));
        m.triangles.push_back(glm::uvec3(3 * i, 3 * i + 1, 3 * i + 2));
    }
    return m;
}

void ExpectInvariants(const Bvh& bvh, const std::vector<Bounds3>& prims, uint32_t maxLeaf) {
    std::vector<int> seen(prims.size(), 0);
    ASSERT_EQ(bvh.primitives.size(), prims.size());
    std::vector<int> stackDepth = {0};
    std::vector<uint32_t> stack = {0};
    int maxDepth = 0;
    while (!stack.empty()) {
        const uint32_t i = stack.back();
        const int depth = stackDepth.back();
        stack.pop_back();
        stackDepth.pop_back();
        maxDepth = std::max(maxDepth, depth);
        const BvhNode& n = bvh.nodes.at(i);
        if (n.count > 0) {
            EXPECT_LE(n.count, maxLeaf);
            for (uint32_t k = n.offset; k < n.offset + n.count; ++k) {
                const uint32_t p = bvh.primitives.at(k);
                ++seen.at(p);
                EXPECT_TRUE(n.bounds.Contains(prims[p])) << "leaf " << i << " does not bound " << p;
            }
        } else {
            ASSERT_LT(n.offset + 1, bvh.nodes.size());
            ASSERT_GT(n.offset, i);  // children come after their parent: no cycles
            for (uint32_t c : {n.offset, n.offset + 1}) {
                EXPECT_TRUE(n.bounds.Contains(bvh.nodes[c].bounds))
                    << "node " << i << " child " << c;
                stack.push_back(c);
                stackDepth.push_back(depth + 1);
            }
        }
    }
    for (size_t p = 0; p < prims.size(); ++p)
        EXPECT_EQ(seen[p], 1) << "primitive " << p;
    EXPECT_EQ(bvh.depth, maxDepth);
    EXPECT_LE(bvh.depth, kBvhMaxDepth);
}

TEST(Bvh, EveryPrimitiveIsInExactlyOneLeafAndParentsBoundChildren) {
    for (size_t count : {1u, 2u, 5u, 1000u, 20000u}) {
        const std::vector<Bounds3> prims = TriangleBounds(RandomSoup(count, uint32_t(count)));
        ExpectInvariants(BuildBvh(prims), prims, 4);
    }
    const std::vector<Bounds3> sphere =
        TriangleBounds(MakeBumpySphere({.rings = 40, .segments = 80}));
    const Bvh bvh = BuildBvh(sphere);
    ExpectInvariants(bvh, sphere, 4);
    EXPECT_LT(bvh.depth, 30);  // 6240 triangles: SAH keeps it near log2
}

TEST(Bvh, CoincidentPrimitivesStillGetSmallLeaves) {
    // Identical boxes: no plane separates them, so the builder halves by index.
    Bounds3 b;
    b.Extend({0, 0, 0});
    b.Extend({1, 1, 1});
    const std::vector<Bounds3> prims(1000, b);
    const Bvh bvh = BuildBvh(prims);
    ExpectInvariants(bvh, prims, 4);
}

TEST(Bvh, TraversalEqualsBruteForceOnRandomRays) {
    const TriangleMesh soup = RandomSoup(3000, 7);
    const Bvh bvh = BuildBvh(TriangleBounds(soup));
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int hits = 0;
    for (int r = 0; r < 2000; ++r) {
        const glm::vec3 o(u(rng) * 6, u(rng) * 6, u(rng) * 6);
        glm::vec3 d(u(rng), u(rng), u(rng));
        if (r % 10 == 0)
            d = glm::vec3(0.0f, 0.0f, u(rng) > 0 ? 1.0f : -1.0f);  // axis-aligned rays
        const float tMax = r % 3 == 0 ? 2.0f : 1e30f;
        const auto test = [&](uint32_t p, float t) {
            const glm::uvec3 tri = soup.triangles[p];
            TriangleHit h;
            return IntersectTriangle(o, d, soup.positions[tri.x], soup.positions[tri.y],
                                     soup.positions[tri.z], t, &h)
                       ? h.t
                       : t;
        };
        float brute = tMax;
        for (uint32_t p = 0; p < soup.triangles.size(); ++p)
            brute = test(p, brute);
        const float traversed = TraverseBvh(bvh, o, d, tMax, test);
        EXPECT_EQ(traversed, brute) << "ray " << r;
        hits += brute < tMax;
    }
    EXPECT_GT(hits, 400);  // the comparison is not vacuous
}

TEST(Bvh, TransformBoundsCoversTheImage) {
    Bounds3 b;
    b.Extend({-0.5f, -0.5f, -0.5f});
    b.Extend({0.5f, 0.5f, 0.5f});
    glm::mat4 m = glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 0, 1));
    m[3] = glm::vec4(2, 0, 0, 1);
    const Bounds3 t = TransformBounds(b, m);
    const float half = 0.5f * (std::cos(0.7f) + std::sin(0.7f));
    EXPECT_NEAR(t.lo.x, 2.0f - half, 1e-6f);
    EXPECT_NEAR(t.hi.y, half, 1e-6f);
    EXPECT_NEAR(t.hi.z, 0.5f, 1e-6f);
}

// Closed, perturbed meshes; rays from inside and outside aimed exactly at vertices and edge
// midpoints, where a non-watertight test lets rays slip between triangles.
TEST(Bvh, ClosedMeshesLeakNoRaysAtVerticesAndEdges) {
    for (uint32_t seed : {1u, 2u, 3u}) {
        const TriangleMesh m = MakeBumpySphere(
            {.rings = 24, .segments = 48, .bump = 0.15f, .jitter = 0.3f, .seed = seed});
        const Bvh bvh = BuildBvh(TriangleBounds(m));
        std::vector<glm::vec3> targets = m.positions;
        for (const glm::uvec3& t : m.triangles)
            for (int k = 0; k < 3; ++k)
                targets.push_back(0.5f * (m.positions[t[k]] + m.positions[t[(k + 1) % 3]]));
        // From inside every ray must hit. From outside, rays come in along the radius: aimed
        // at a silhouette vertex a ray only grazes it, and rounding may rightly miss.
        std::vector<std::pair<glm::vec3, glm::vec3>> rays;
        for (const glm::vec3& o :
             {glm::vec3(0.0f), glm::vec3(0.013f, -0.021f, 0.017f), glm::vec3(0.1f, 0.05f, -0.08f)})
            for (const glm::vec3& target : targets)
                rays.push_back({o, target - o});
        for (const glm::vec3& target : targets)
            rays.push_back({4.0f * target, -3.0f * target});
        int misses = 0;
        for (const auto& [o, d] : rays) {
            const float t =
                TraverseBvh(bvh, o, d, 1e30f, [&, o = o, d = d](uint32_t p, float tMax) {
                    const glm::uvec3 tri = m.triangles[p];
                    TriangleHit h;
                    return IntersectTriangle(o, d, m.positions[tri.x], m.positions[tri.y],
                                             m.positions[tri.z], tMax, &h)
                               ? h.t
                               : tMax;
                });
            misses += !(t < 1e30f);
        }
        EXPECT_EQ(misses, 0) << "of " << rays.size() << " rays, seed " << seed;
    }
}

TEST(MeshGenerator, BumpySphereIsClosedAndWoundOutwards) {
    const TriangleMesh m = MakeBumpySphere({.rings = 8, .segments = 12, .bump = 0.0f});
    EXPECT_EQ(m.triangles.size(), size_t(2 * 12 * 7));
    std::map<std::pair<uint32_t, uint32_t>, int> edges;  // directed edge -> uses
    for (const glm::uvec3& t : m.triangles) {
        for (int k = 0; k < 3; ++k)
            ++edges[{t[k], t[(k + 1) % 3]}];
        const glm::vec3 n =
            glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
        EXPECT_GT(glm::dot(n, m.positions[t.x] + m.positions[t.y] + m.positions[t.z]), 0.0f);
    }
    for (const auto& [e, uses] : edges) {
        EXPECT_EQ(uses, 1);
        EXPECT_EQ(edges.count({e.second, e.first}), 1u) << "edge without its opposite: a hole";
    }
    const BumpySphereOptions big = BumpySphereWithTriangles(1000000);
    EXPECT_NEAR(2.0 * big.segments * (big.rings - 1), 1e6, 5e3);
}

}  // namespace
}  // namespace aperture
