// Triangle meshes in the arrays the shaders read: every OBJ file a scene names is loaded
// once, gets its object-space BVH, and its triangles are stored in that BVH's leaf order.
// This part does not depend on the camera frame, so all frames of a render share it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "shaders/shared/gpu_types.h"
#include "tracer/scene/bvh.h"
#include "tracer/scene/obj_loader.h"
#include "tracer/scene/scene.h"

namespace aperture {

struct MeshGeometry {
    struct Mesh {
        std::string path;
        uint32_t rootNode = 0;       // into nodes
        uint32_t firstTriangle = 0;  // into triangles
        uint32_t triangleCount = 0;
        Bounds3 bounds;  // object space
        int bvhDepth = 0;
    };
    std::vector<gpu::GpuBvhNode> nodes;
    std::vector<gpu::GpuTriangle> triangles;
    std::vector<gpu::GpuTriangleNormals> normals;
    std::vector<Mesh> meshes;
    std::vector<int> objectMesh;  // per scene object: index into meshes, -1 for cubes and spheres
    std::vector<std::string>
        warnings;               // the OBJ files' warnings, each with a note naming its OBJECT
    double loadSeconds = 0.0;   // reading and parsing the OBJ files
    double buildSeconds = 0.0;  // building the BVHs and the GPU arrays

    size_t Bytes() const;
};

/// Appends one mesh (its BVH built here) and returns its index in geometry.meshes.
uint32_t AppendMesh(const TriangleMesh& mesh, const std::string& path, MeshGeometry& geometry);

/// Loads the OBJ file of every Mesh object (objects naming the same file share one copy).
/// OBJ errors keep their own FILE:LINE:COL and gain a note line naming the OBJECT and the
/// scene line that referenced the file.
std::shared_ptr<const MeshGeometry> LoadSceneMeshes(const Scene& scene,
                                                    const ObjLoadOptions& options = {});

/// Flattens a BVH for the GPU: node offsets shifted by nodeBase (interior) or primitiveBase
/// (leaves).
void AppendGpuNodes(const Bvh& bvh, uint32_t nodeBase, uint32_t primitiveBase,
                    std::vector<gpu::GpuBvhNode>& out);

}  // namespace aperture
