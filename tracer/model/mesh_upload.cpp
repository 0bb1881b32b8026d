#include "tracer/model/mesh_upload.h"

#include <bit>
#include <chrono>
#include <map>

#include "tracer/scene/gltf_loader.h"
#include "tracer/scene/parser.h"
#include "tracer/scene/tokenizer.h"

namespace aperture {
namespace {

static_assert(kBvhMaxDepth <= int(gpu::kBvhStackSize),
              "the GLSL traversal stack must hold the deepest BVH");

double Now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

float Bits(uint32_t u) {
    return std::bit_cast<float>(u);
}

std::string ObjectNote(const Scene& scene, size_t object) {
    const SourceLoc& loc = scene.objects[object].loc;
    return FormatDiagnostic(loc.file, loc.line, loc.column, "note",
                            "in the OBJ file of OBJECT " + std::to_string(object));
}

}  // namespace

size_t MeshGeometry::Bytes() const {
    return nodes.size() * sizeof(gpu::GpuBvhNode) + triangles.size() * sizeof(gpu::GpuTriangle) +
           normals.size() * sizeof(gpu::GpuTriangleNormals);
}

void AppendGpuNodes(const Bvh& bvh, uint32_t nodeBase, uint32_t primitiveBase,
                    std::vector<gpu::GpuBvhNode>& out) {
    for (const BvhNode& n : bvh.nodes) {
        const uint32_t offset = n.offset + (n.count > 0 ? primitiveBase : nodeBase);
        out.push_back(
            {glm::vec4(n.bounds.lo, Bits(offset)), glm::vec4(n.bounds.hi, Bits(n.count))});
    }
}

uint32_t AppendMesh(const TriangleMesh& mesh, const std::string& path, MeshGeometry& g) {
    std::vector<Bounds3> bounds(mesh.triangles.size());
    MeshGeometry::Mesh m;
    m.path = path;
    for (size_t i = 0; i < mesh.triangles.size(); ++i) {
        for (int k = 0; k < 3; ++k)
            bounds[i].Extend(mesh.positions[mesh.triangles[i][k]]);
        m.bounds.Extend(bounds[i]);
    }
    const Bvh bvh = BuildBvh(bounds);
    m.rootNode = uint32_t(g.nodes.size());
    m.firstTriangle = uint32_t(g.triangles.size());
    m.triangleCount = uint32_t(mesh.triangles.size());
    m.bvhDepth = bvh.depth;
    AppendGpuNodes(bvh, m.rootNode, m.firstTriangle, g.nodes);
    for (uint32_t p : bvh.primitives) {
        const glm::uvec3 t = mesh.triangles[p];
        uint32_t normals = 0;  // 1 + index, 0 = use the geometric normal
        if (mesh.TriangleHasNormals(p)) {
            const glm::ivec3 n = mesh.triangleNormals[p];
            g.normals.push_back({glm::vec4(mesh.normals[n.x], 0.0f),
                                 glm::vec4(mesh.normals[n.y], 0.0f),
                                 glm::vec4(mesh.normals[n.z], 0.0f)});
            normals = uint32_t(g.normals.size());
        }
        g.triangles.push_back({glm::vec4(mesh.positions[t.x], Bits(normals)),
                               glm::vec4(mesh.positions[t.y], 0.0f),
                               glm::vec4(mesh.positions[t.z], 0.0f)});
    }
    g.meshes.push_back(std::move(m));
    return uint32_t(g.meshes.size() - 1);
}

std::shared_ptr<const MeshGeometry> LoadSceneMeshes(const Scene& scene,
                                                    const ObjLoadOptions& options) {
    auto g = std::make_shared<MeshGeometry>();
    g->objectMesh.assign(scene.objects.size(), -1);
    std::map<std::string, int> byPath;
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        const Object& object = scene.objects[k];
        if (object.type != ShapeType::Mesh)
            continue;
        if (auto it = byPath.find(object.meshPath); it != byPath.end()) {
            g->objectMesh[k] = it->second;
            continue;
        }
        const double t0 = Now();
        std::vector<std::string> warnings;
        TriangleMesh mesh;
        try {
            mesh = LoadMeshFile(object.meshPath, &warnings, options);
        } catch (const SceneError& e) {
            throw SceneError(std::string(e.what()) + "\n" + ObjectNote(scene, k));
        }
        for (const std::string& w : warnings)
            g->warnings.push_back(w + "\n" + ObjectNote(scene, k));
        const double t1 = Now();
        const int index = int(AppendMesh(mesh, object.meshPath, *g));
        g->loadSeconds += t1 - t0;
        g->buildSeconds += Now() - t1;
        byPath.emplace(object.meshPath, index);
        g->objectMesh[k] = index;
    }
    return g;
}

}  // namespace aperture
