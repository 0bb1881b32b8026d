// Bounding volume hierarchies built on the host with the binned surface-area heuristic, in the
// flat layout the GPU traverses (shaders/lib/bvh.glsl): the two children of a node are
// adjacent, a leaf names a contiguous range of `primitives`. One BVH per mesh over its
// object-space triangles, and one top-level BVH per frame over every shape's world bounds.
// The reference traversal and ray/triangle test here mirror the GLSL ones, for tests.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <limits>
#include <span>
#include <vector>

namespace aperture {

struct Bounds3 {
    glm::vec3 lo{std::numeric_limits<float>::infinity()};
    glm::vec3 hi{-std::numeric_limits<float>::infinity()};

    void Extend(glm::vec3 p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void Extend(const Bounds3& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool Empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    glm::vec3 Centroid() const { return 0.5f * (lo + hi); }
    float SurfaceArea() const {
        if (Empty())
            return 0.0f;
        const glm::vec3 d = hi - lo;
        return 2.0f * (d.x * d.y + d.y * d.z + d.z * d.x);
    }
    bool Contains(const Bounds3& b) const {
        return glm::all(glm::lessThanEqual(lo, b.lo)) && glm::all(glm::greaterThanEqual(hi, b.hi));
    }
};

/// Bounds of the affine image of `b` (its eight corners).
Bounds3 TransformBounds(const Bounds3& b, const glm::mat4& m);

/// Nodes of one BVH. count == 0: interior node whose children are nodes offset and offset + 1;
/// count > 0: leaf holding primitives[offset .. offset + count).
struct BvhNode {
    Bounds3 bounds;
    uint32_t offset = 0;
    uint32_t count = 0;
};

/// The traversal stack in shaders/lib/bvh.glsl has this many entries; the builder makes a
/// leaf at this depth whatever its size, so the stack can never overflow.
constexpr int kBvhMaxDepth = 40;

struct BvhBuildOptions {
    uint32_t maxLeafSize = 4;    // leaves may be larger only where no split separates primitives
    int bins = 16;               // SAH candidate planes per axis: bins - 1
    float traversalCost = 1.0f;  // cost of visiting a node, relative to one primitive test
};

struct Bvh {
    std::vector<BvhNode> nodes;        // nodes[0] is the root
    std::vector<uint32_t> primitives;  // leaf order -> index of the input primitive
    int depth = 0;                     // longest root-to-leaf path, in edges
};

/// Builds the BVH of primitives with these bounds (at least one).
Bvh BuildBvh(std::span<const Bounds3> primitiveBounds, const BvhBuildOptions& options = {});

/// Slab test of the ray o + t d against `b` for t in [0, tMax), conservative by a few ulps
/// (Ize 2013) so boxes built from exact vertex coordinates never lose a triangle on their
/// faces. `invDir` from SafeInverse.
bool IntersectBounds(const Bounds3& b, glm::vec3 o, glm::vec3 invDir, float tMax, float* tEnter);
/// 1 / d with zero components replaced by a tiny value of the same sign (no 0 * inf = NaN).
glm::vec3 SafeInverse(glm::vec3 d);

/// Nearest-hit traversal in the GPU's order (nearer child first). `intersect(prim, tMax)`
/// returns the primitive's hit distance if it is below tMax, else tMax. Returns the nearest
/// distance found, tMax when none.
float TraverseBvh(const Bvh& bvh, glm::vec3 o, glm::vec3 d, float tMax,
                  const std::function<float(uint32_t primitive, float tMax)>& intersect);

struct TriangleHit {
    float t = 0.0f;
    float b1 = 0.0f;  // barycentric weight of v1
    float b2 = 0.0f;  // barycentric weight of v2
};

/// Watertight ray/triangle intersection (Woop, Benthin and Wald 2013), both sides, t in
/// (0, tMax): the same operations as shaders/lib/triangle.glsl. A ray through a shared edge
/// or vertex hits at least one of the triangles around it.
bool IntersectTriangle(glm::vec3 o, glm::vec3 d, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2,
                       float tMax, TriangleHit* hit);

}  // namespace aperture
