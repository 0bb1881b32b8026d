// Wavefront OBJ loading for OBJECT blocks whose type is a .obj path. Real files are messy, so
// the loader accepts what exporters write (n-gons, concave ones included; negative indices;
// every v/vt/vn corner form; CRLF, a BOM, no final newline, `\` continuations) and rejects
// with FILE:LINE:COL what it cannot read faithfully (bad numbers and indices, UTF-16 or binary
// files, meshes without a single usable triangle). Only geometry is kept: materials, groups
// and smoothing statements are ignored quietly, lines and points with one warning.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace aperture {

/// Triangles in the file's (object) space. Winding as in the file: counter-clockwise seen from
/// the front, which is where the geometric normal cross(v1 - v0, v2 - v0) points.
struct TriangleMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;           // `vn` lines, normalised (zero ones stay zero)
    std::vector<glm::uvec3> triangles;        // indices into positions
    std::vector<glm::ivec3> triangleNormals;  // indices into normals, -1 where the face had none;
                                              // empty when no face has normals

    bool HasNormals() const { return !triangleNormals.empty(); }
    /// Shading normals of triangle i are usable: every corner has one.
    bool TriangleHasNormals(size_t i) const {
        return HasNormals() && triangleNormals[i].x >= 0 && triangleNormals[i].y >= 0 &&
               triangleNormals[i].z >= 0;
    }
};

struct ObjLoadOptions {
    bool strict = false;  // warnings become errors (aperture render --strict)
};

/// Reads the OBJ file at `path`. Warnings ("FILE:LINE:COL: warning: ...") are appended to
/// *warnings; errors throw SceneError ("FILE:LINE:COL: error: ...").
TriangleMesh LoadObj(const std::string& path, std::vector<std::string>* warnings,
                     const ObjLoadOptions& options = {});

/// Parses OBJ text; `fileName` names it in diagnostics.
TriangleMesh ParseObjText(std::string_view text, const std::string& fileName,
                          std::vector<std::string>* warnings, const ObjLoadOptions& options = {});

/// Ear clipping of a simple polygon (convex or concave) in its own plane: returns triangles
/// as index triples into `polygon`, counter-clockwise about the polygon's Newell normal, so
/// they keep the polygon's orientation. n - 2 triangles for n >= 3 points.
std::vector<glm::uvec3> TriangulatePolygon(const std::vector<glm::vec3>& polygon);

}  // namespace aperture
