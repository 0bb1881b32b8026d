// Any scene, whatever edition it was read from, written as a 2014 scene file: the edition
// Aperture was built on and the one every other tool of the project reads. Parsing the
// result gives the same scene model bit for bit (each float is written as the shortest text
// that reads back as it), so it renders the same image.
#pragma once

#include <string>

#include "tracer/scene/scene.h"

namespace aperture {

struct Cis2014WriteOptions {
    // Mesh paths are written relative to this folder (the output file's), so that the file
    // finds its meshes from where it is written; empty: as the model holds them.
    std::string outputDir;
};

/// The scene as 2014 text: 10-line materials, the camera's keyframes, every object's frames.
/// The path depth (the later editions' DEPTH) is written as a camera DEPTH line, which
/// Aperture's 2014 reader accepts (docs/scene-editions.md).
std::string WriteCis2014(const Scene& scene, const Cis2014WriteOptions& options = {});

}  // namespace aperture
