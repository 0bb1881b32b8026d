// glTF 2.0 meshes (.gltf with its buffers, or binary .glb) for OBJECT blocks, read with
// tinygltf (Debian's libtinygltf-dev, used header-only: no run-time library). Geometry only:
// every triangle primitive of the default scene's node tree, placed by the nodes' transforms,
// so the mesh is in the file's scene space as an OBJ export of the same file would be.
#pragma once

#include <string>
#include <vector>

#include "tracer/scene/obj_loader.h"

namespace aperture {

/// Reads the glTF file at `path` (a .glb if it starts with the binary magic "glTF").
/// Warnings ("FILE: warning: ...") go to *warnings; errors throw SceneError ("FILE:1:1:
/// error: ...": glTF errors have no useful line).
TriangleMesh LoadGltf(const std::string& path, std::vector<std::string>* warnings,
                      const ObjLoadOptions& options = {});

/// LoadObj or LoadGltf by the file's extension (.obj; .gltf or .glb).
TriangleMesh LoadMeshFile(const std::string& path, std::vector<std::string>* warnings,
                          const ObjLoadOptions& options = {});

}  // namespace aperture
