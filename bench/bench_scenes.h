// Scenes the benchmarks sweep over, derived from the sample scene so that every variant
// measures the same objects: closed (the Cornell box) or open (the walls removed).
#pragma once

#include <cstdint>
#include <string>

#include "tracer/scene/scene.h"

namespace aperture::bench {

/// scenes/sampleScene.txt as shipped.
Scene SampleClosed();

/// The integer in environment variable `name` (benchmark sizes), else `fallback`.
int EnvInt(const char* name, int fallback);

/// The sample without its five walls: most paths escape after a bounce or two.
Scene SampleOpen();

/// The sample scene with a bumpy-sphere OBJ of about `triangles` triangles in front of its
/// spheres (as bench/mesh_bench.cpp places it), written once per size to a temporary folder
/// (aperture-bench-meshes) and kept there.
Scene SampleWithMesh(int64_t triangles);

/// The sample with each object given its own copy of its material, `copies` times over, so
/// the material table grows without changing the image.
Scene SampleWithMaterials(int count);

}  // namespace aperture::bench
