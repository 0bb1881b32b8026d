// Which cubes the shaders test as world slabs (lib/intersect.glsl, IntersectWorldBox): an
// axis-aligned cube, thick against the float spacing of its world position on every axis,
// gets its world bounds in the shape record; any other keeps the object-space test.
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

/// Sets shape.worldLo/worldHi for a cube whose exact object-to-world map `toWorld` has one
/// non-zero entry per row of its linear part (quarter turns are exact, see ObjectToWorldExact)
/// and is thick enough; else leaves worldLo.w = 0 (the object-space test).
void SetWorldSlab(const glm::dmat4& toWorld, gpu::GpuShape& shape);

}  // namespace aperture
