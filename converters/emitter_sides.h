// Where a converted emitter must shine from both sides. The tracer's emitters shine both ways,
// Mitsuba's area emitters outward only (flip_normals: inward only). A closed emitter whose
// inside no path can reach needs one side; the converter gives an emitter a second, flipped
// shape just inside it (so both sides shine) where something else reaches into it.
#pragma once

#include <cstddef>

#include "tracer/scene/scene.h"

namespace aperture {

/// Whether another cube's or sphere's (or any mesh's) bounding box overlaps the inside of
/// object `index`'s bounding box at camera frame `frame`: a path inside that object (glass),
/// or on a surface that pierces the emitter, may then meet the emitter from within.
/// Conservative: boxes, not shapes.
bool EmitterInsideReachable(const Scene& scene, size_t index, int frame);

/// How far inside the emitter the flipped shape sits, relative to its size: small enough that
/// nothing fits between the two shells in the scenes at hand, large enough for float hits.
constexpr float kInnerShellScale = 1.0f - 1e-4f;

}  // namespace aperture
