#include "converters/emitter_sides.h"

#include <algorithm>
#include <limits>

namespace aperture {

namespace {

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
};

// World bounds of the unit shape's box [-0.5, 0.5]^3 under the object's matrix.
Box WorldBox(const Object& o, int frame) {
    const glm::mat4 m = ObjectToWorld(o.FrameAt(frame));
    Box b;
    for (int k = 0; k < 8; ++k) {
        const glm::vec4 c((k & 1) ? 0.5f : -0.5f, (k & 2) ? 0.5f : -0.5f, (k & 4) ? 0.5f : -0.5f, 1.0f);
        const glm::vec3 p(m * c);
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    return b;
}

bool Overlap(const Box& a, const Box& b) {
    return glm::all(glm::lessThan(a.lo, b.hi)) && glm::all(glm::lessThan(b.lo, a.hi));
}

}  // namespace

bool EmitterInsideReachable(const Scene& scene, size_t index, int frame) {
    const Box emitter = WorldBox(scene.objects[index], frame);
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        if (k == index)
            continue;
        const Object& o = scene.objects[k];
        // A mesh's bounds are in its OBJ file: assume it may reach in.
        if (o.type == ShapeType::Mesh || Overlap(emitter, WorldBox(o, frame)))
            return true;
    }
    return false;
}

}  // namespace aperture
