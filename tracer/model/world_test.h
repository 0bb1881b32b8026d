// Which cubes and spheres the shaders test in world space (lib/intersect.glsl): an
// axis-aligned cube, thick against the float spacing of its world position on every axis,
// gets its world bounds in the shape record (IntersectSlabs, with the ray's shared reciprocal);
// a sphere scaled alike on every axis, its world centre and squared radius
// (IntersectWorldSphere, with the ray's shared 1 / dot(d, d)). Any other keeps the
// object-space test.
#pragma once

#include <glm/glm.hpp>

#include "shaders/shared/gpu_types.h"

namespace aperture {

/// The least extent of a world-slab cube on each axis, in float spacings (ulps) of its
/// largest bound there. The slab test's t is off from the object-space face by a few ulps of
/// the position (the bound's rounding, the subtraction and the product); at 256 ulps that is
/// under 1% of the cube's thickness, so near and far faces never trade places. A thinner cube
/// (the 1e-6 slab of scenes/stress/thin_slab_1e-6.txt at y = 8 is half an ulp thick) keeps the
/// object-space test, whose t agrees with the object-space hit point by construction.
inline constexpr float kWorldSlabMinUlps = 256.0f;

/// Sets shape.worldLo/worldHi from the exact object-to-world map `toWorld` (quarter turns are
/// exact, see ObjectToWorldExact): for a cube whose linear part has one non-zero entry per row
/// and is thick enough, worldLo = (bounds minimum, 1), worldHi = (bounds maximum, 0); for a
/// sphere whose linear part has one non-zero entry per row, all of one magnitude, worldLo =
/// (centre, 1), worldHi = (squared radius, 0, 0, 0); else worldLo.w = 0 (the object test).
void SetWorldTest(const glm::dmat4& toWorld, gpu::GpuShape& shape);

}  // namespace aperture
