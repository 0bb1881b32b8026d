#include "tracer/scene/bvh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aperture {

Bounds3 TransformBounds(const Bounds3& b, const glm::mat4& m) {
    Bounds3 out;
    if (b.Empty())
        return out;
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 p((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y,
                          (c & 4) ? b.hi.z : b.lo.z);
        out.Extend(glm::vec3(m * glm::vec4(p, 1.0f)));
    }
    return out;
}

namespace {

class Builder {
public:
    Builder(std::span<const Bounds3> bounds, const BvhBuildOptions& options, Bvh& out)
        : bounds_(bounds), options_(options), out_(out) {
        centroids_.reserve(bounds.size());
        for (const Bounds3& b : bounds)
            centroids_.push_back(b.Centroid());
    }

    void Build(uint32_t node, uint32_t begin, uint32_t end, int depth) {
        out_.depth = std::max(out_.depth, depth);
        uint32_t* prims = out_.primitives.data();
        Bounds3 box, centroidBox;
        for (uint32_t i = begin; i < end; ++i) {
            box.Extend(bounds_[prims[i]]);
            centroidBox.Extend(centroids_[prims[i]]);
        }
        out_.nodes[node].bounds = box;
        const uint32_t count = end - begin;
        if (count == 1 || depth >= kBvhMaxDepth)
            return MakeLeaf(node, begin, count);

        uint32_t mid = begin + count / 2;
        const glm::vec3 extent = centroidBox.hi - centroidBox.lo;
        const int axis =
            extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
        if (extent[axis] > 0.0f) {
            // SAH: a node costs its traversal plus each child's primitives weighted by the
            // chance (area ratio) that a ray through the node enters that child.
            const Split split = BestSplit(begin, end, centroidBox);
            const float area = box.SurfaceArea();
            const float splitCost = area > 0.0f ? options_.traversalCost + split.cost / area : 0.0f;
            if (count <= options_.maxLeafSize && float(count) <= splitCost)
                return MakeLeaf(node, begin, count);
            if (std::isfinite(split.cost)) {
                const float lo = centroidBox.lo[split.axis];
                const float scale = float(options_.bins) / (centroidBox.hi[split.axis] - lo);
                const auto left = [&](uint32_t p) {
                    return BinOf(centroids_[p][split.axis], lo, scale) < split.bin;
                };
                mid = uint32_t(std::partition(prims + begin, prims + end, left) - prims);
            }
            if (mid == begin || mid == end)
                mid = begin + count / 2;  // no separating plane: halve
        } else if (count <= options_.maxLeafSize) {
            return MakeLeaf(node, begin, count);
        }
        // (Coincident centroids: halves in index order, so leaves stay small.)
        const uint32_t child = uint32_t(out_.nodes.size());
        out_.nodes.resize(out_.nodes.size() + 2);
        out_.nodes[node].offset = child;
        out_.nodes[node].count = 0;
        Build(child, begin, mid, depth + 1);
        Build(child + 1, mid, end, depth + 1);
    }

private:
    struct Split {
        int axis = 0;
        int bin = 1;                                          // primitives in bins below go left
        float cost = std::numeric_limits<float>::infinity();  // sum of area x count of the children
    };

    int BinOf(float c, float lo, float scale) const {
        return std::clamp(int((c - lo) * scale), 0, options_.bins - 1);
    }

    Split BestSplit(uint32_t begin, uint32_t end, const Bounds3& centroidBox) const {
        Split best;
        const int bins = options_.bins;
        std::vector<Bounds3> binBounds(bins), rightBounds(bins);
        std::vector<uint32_t> binCounts(bins);
        for (int axis = 0; axis < 3; ++axis) {
            const float lo = centroidBox.lo[axis];
            const float width = centroidBox.hi[axis] - lo;
            if (!(width > 0.0f))
                continue;
            const float scale = float(bins) / width;
            std::fill(binBounds.begin(), binBounds.end(), Bounds3{});
            std::fill(binCounts.begin(), binCounts.end(), 0u);
            for (uint32_t i = begin; i < end; ++i) {
                const uint32_t p = out_.primitives[i];
                const int b = BinOf(centroids_[p][axis], lo, scale);
                binBounds[b].Extend(bounds_[p]);
                ++binCounts[b];
            }
            // Sweep from the right for the right-hand areas, then from the left.
            Bounds3 acc;
            for (int b = bins - 1; b > 0; --b) {
                acc.Extend(binBounds[b]);
                rightBounds[b] = acc;
            }
            Bounds3 leftBox;
            uint32_t leftCount = 0, total = end - begin;
            for (int b = 1; b < bins; ++b) {
                leftBox.Extend(binBounds[b - 1]);
                leftCount += binCounts[b - 1];
                if (leftCount == 0 || leftCount == total)
                    continue;
                const float cost = leftBox.SurfaceArea() * float(leftCount) +
                                   rightBounds[b].SurfaceArea() * float(total - leftCount);
                if (cost < best.cost)
                    best = {axis, b, cost};
            }
        }
        return best;
    }

    void MakeLeaf(uint32_t node, uint32_t begin, uint32_t count) {
        out_.nodes[node].offset = begin;
        out_.nodes[node].count = count;
    }

    std::span<const Bounds3> bounds_;
    const BvhBuildOptions& options_;
    Bvh& out_;
    std::vector<glm::vec3> centroids_;
};

}  // namespace

Bvh BuildBvh(std::span<const Bounds3> primitiveBounds, const BvhBuildOptions& options) {
    if (primitiveBounds.empty())
        throw std::invalid_argument("BuildBvh: no primitives");
    Bvh bvh;
    bvh.primitives.resize(primitiveBounds.size());
    for (uint32_t i = 0; i < bvh.primitives.size(); ++i)
        bvh.primitives[i] = i;
    bvh.nodes.reserve(2 * primitiveBounds.size());
    bvh.nodes.resize(1);
    Builder(primitiveBounds, options, bvh).Build(0, 0, uint32_t(primitiveBounds.size()), 0);
    return bvh;
}

glm::vec3 SafeInverse(glm::vec3 d) {
    glm::vec3 inv;
    for (int i = 0; i < 3; ++i) {
        const float x = std::abs(d[i]) > 1e-30f ? d[i] : std::copysign(1e-30f, d[i]);
        inv[i] = 1.0f / x;
    }
    return inv;
}

bool IntersectBounds(const Bounds3& b, glm::vec3 o, glm::vec3 invDir, float tMax, float* tEnter) {
    const glm::vec3 t0 = (b.lo - o) * invDir;
    const glm::vec3 t1 = (b.hi - o) * invDir;
    const glm::vec3 tNear = glm::min(t0, t1), tFar = glm::max(t0, t1);
    const float enter = std::max(std::max(tNear.x, tNear.y), std::max(tNear.z, 0.0f));
    // 1 + 2 gamma(3): the rounding of the three slab distances cannot exclude a true hit.
    const float exit = std::min(std::min(tFar.x, tFar.y), tFar.z) * 1.0000004f;
    *tEnter = enter;
    return enter <= exit && enter < tMax;
}

float TraverseBvh(const Bvh& bvh, glm::vec3 o, glm::vec3 d, float tMax,
                  const std::function<float(uint32_t, float)>& intersect) {
    const glm::vec3 inv = SafeInverse(d);
    float tEnter;
    if (!IntersectBounds(bvh.nodes[0].bounds, o, inv, tMax, &tEnter))
        return tMax;
    uint32_t stack[kBvhMaxDepth];
    int top = 0;
    uint32_t node = 0;
    for (;;) {
        const BvhNode& n = bvh.nodes[node];
        if (n.count > 0) {
            for (uint32_t i = 0; i < n.count; ++i)
                tMax = intersect(bvh.primitives[n.offset + i], tMax);
        } else {
            float t0, t1;
            const bool hit0 = IntersectBounds(bvh.nodes[n.offset].bounds, o, inv, tMax, &t0);
            const bool hit1 = IntersectBounds(bvh.nodes[n.offset + 1].bounds, o, inv, tMax, &t1);
            if (hit0 && hit1) {
                const bool firstNear = t0 <= t1;
                stack[top++] = firstNear ? n.offset + 1 : n.offset;
                node = firstNear ? n.offset : n.offset + 1;
                continue;
            }
            if (hit0 || hit1) {
                node = hit0 ? n.offset : n.offset + 1;
                continue;
            }
        }
        if (top == 0)
            break;
        node = stack[--top];
    }
    return tMax;
}

bool IntersectTriangle(glm::vec3 o, glm::vec3 d, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2,
                       float tMax, TriangleHit* hit) {
    // Shear and scale so the ray runs along +z from the origin (the dominant axis is z).
    const glm::vec3 ad = glm::abs(d);
    const int kz = ad.x >= ad.y && ad.x >= ad.z ? 0 : (ad.y >= ad.z ? 1 : 2);
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (d[kz] < 0.0f)
        std::swap(kx, ky);  // keep the winding
    const float sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = 1.0f / d[kz];
    const glm::vec3 a = v0 - o, b = v1 - o, c = v2 - o;
    const float ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
    const float bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
    const float cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];
    // Edge functions: each depends only on its edge's two vertices and flips sign exactly
    // for the neighbour that shares the edge, so no ray passes between the two.
    const float u = cx * by - cy * bx;
    const float v = ax * cy - ay * cx;
    const float w = bx * ay - by * ax;
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f))
        return false;
    const float det = u + v + w;
    if (det == 0.0f)
        return false;
    const float t = u * (sz * a[kz]) + v * (sz * b[kz]) + w * (sz * c[kz]);
    const float sign = det < 0.0f ? -1.0f : 1.0f;
    if (t * sign <= 0.0f || t * sign >= tMax * std::abs(det))
        return false;
    const float invDet = 1.0f / det;
    hit->t = t * invDet;
    hit->b1 = v * invDet;
    hit->b2 = w * invDet;
    return hit->t < tMax;
}

}  // namespace aperture
