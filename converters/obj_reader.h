// A minimal Wavefront OBJ reader for the converters: vertex positions and polygon faces
// (fan-triangulated), enough for POV-Ray's mesh2. Normals, texture coordinates, groups and
// materials are ignored: the tracer shades meshes flat with the scene's material.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace aperture {

struct ObjMesh {
    std::vector<glm::vec3> positions;
    std::vector<std::array<int, 3>> triangles;  // 0-based indices into positions
};

/// Reads `path`. Throws std::runtime_error "PATH:LINE: error: ..." for malformed or
/// out-of-range vertex references.
ObjMesh ReadObj(const std::string& path);

/// Parses OBJ text; `name` labels diagnostics.
ObjMesh ParseObj(const std::string& text, const std::string& name);

}  // namespace aperture
