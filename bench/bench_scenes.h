// The scenes the benchmarks render, each a file that `aperture render` can render as well
// (bench/check_agreement.py renders a row's file with the row's flags): the shipped sample
// scene and its open box, scenes/materials.txt, scenes/meshes/meshScene.txt, the heavy-shading
// scene, and scenes written once into a temporary folder (aperture-bench-meshes): the sample
// with a bumpy-sphere OBJ, and with a grown material table.
#pragma once

#include <cstdint>
#include <string>

#include "tracer/scene/scene.h"

namespace aperture::bench {

/// The integer in environment variable `name` (benchmark sizes), else `fallback`.
int EnvInt(const char* name, int fallback);

/// A scene file and the name of its row segment.
struct BenchScene {
    std::string name;  // the row's scene segment
    std::string path;  // the file
};
BenchScene SampleClosedFile();  // scenes/sampleScene.txt
BenchScene SampleOpenFile();    // bench/scenes/sample_open.txt (no walls)
BenchScene MaterialsFile();     // scenes/materials.txt
BenchScene MeshSceneFile();     // scenes/meshes/meshScene.txt
BenchScene HeavyShadingFile();  // bench/scenes/heavy_shading.txt
/// The sample scene with a bumpy-sphere OBJ of about `triangles` triangles in front of its
/// spheres (as bench/mesh_bench.cpp places it).
BenchScene MeshFile(int64_t triangles);
/// The sample with copies of its white wall's material appended up to `count` materials: the
/// objects keep theirs, so the image is the same and only the table each hit indexes grows.
BenchScene MaterialTableFile(int count);

/// scenes/sampleScene.txt as shipped, parsed.
Scene SampleClosed();

}  // namespace aperture::bench
