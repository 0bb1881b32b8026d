#include "tracer/scene/gltf_loader.h"

// tinygltf's implementation lives in this one file. Images are never decoded (Aperture has no
// textures), so stb_image is left out; Debian's tiny_gltf.h takes its JSON parser from
// nlohmann-json3-dev, the same header the JSON scene reader uses.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "tracer/scene/parser.h"
#include "tracer/scene/tokenizer.h"

namespace aperture {
namespace {

bool IgnoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                 const unsigned char*, int, void*) {
    return true;
}

std::string Lower(std::string s) {
    for (char& c : s)
        c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return s;
}

class GltfReader {
public:
    GltfReader(const std::string& path, const tinygltf::Model& model,
               std::vector<std::string>* warnings, bool strict)
        : path_(path), model_(model), warnings_(warnings), strict_(strict) {}

    TriangleMesh Read() {
        std::vector<int> roots;
        const int sceneIndex = model_.defaultScene >= 0 ? model_.defaultScene : 0;
        if (sceneIndex < int(model_.scenes.size())) {
            roots = model_.scenes[size_t(sceneIndex)].nodes;
        } else {  // no scenes: every mesh once, untransformed
            for (size_t m = 0; m < model_.meshes.size(); ++m)
                AppendMesh(model_.meshes[m], glm::dmat4(1.0));
        }
        for (int root : roots)
            Visit(root, glm::dmat4(1.0), 0);
        if (mesh_.triangles.empty())
            Error("no triangles in the glTF file (expected a mesh with TRIANGLES primitives)");
        if (!mesh_.normals.empty())
            mesh_.triangleNormals = std::move(triangleNormals_);
        return std::move(mesh_);
    }

private:
    [[noreturn]] void Error(const std::string& message) const {
        throw SceneError(FormatDiagnostic(path_, 1, 1, "error", message));
    }
    void Warn(const std::string& message) {
        if (strict_)
            Error(message);
        if (warnings_)
            warnings_->push_back(path_ + ": warning: " + message);
    }

    void Visit(int index, const glm::dmat4& parent, int depth) {
        if (index < 0 || index >= int(model_.nodes.size()) || depth > 256)
            Error("node " + std::to_string(index) + " does not exist or the node tree has a cycle");
        const tinygltf::Node& node = model_.nodes[size_t(index)];
        glm::dmat4 local(1.0);
        if (node.matrix.size() == 16) {
            local = glm::make_mat4(node.matrix.data());
        } else {
            if (node.translation.size() == 3)
                local = glm::translate(local, glm::make_vec3(node.translation.data()));
            if (node.rotation.size() == 4)  // glTF quaternions are x, y, z, w
                local *= glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0],
                                                   node.rotation[1], node.rotation[2]));
            if (node.scale.size() == 3)
                local = glm::scale(local, glm::make_vec3(node.scale.data()));
        }
        const glm::dmat4 world = parent * local;
        if (node.mesh >= 0 && node.mesh < int(model_.meshes.size()))
            AppendMesh(model_.meshes[size_t(node.mesh)], world);
        for (int child : node.children)
            Visit(child, world, depth + 1);
    }

    // The accessor's elements as doubles, `components` per element.
    std::vector<double> ReadAccessor(int index, int components, const char* what) const {
        if (index < 0 || index >= int(model_.accessors.size()))
            Error(std::string(what) + " accessor " + std::to_string(index) + " does not exist");
        const tinygltf::Accessor& a = model_.accessors[size_t(index)];
        if (a.sparse.isSparse)
            Error(std::string(what) + ": sparse accessors are not supported");
        if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) != components)
            Error(std::string(what) + " accessor has the wrong element type");
        std::vector<double> out(a.count * size_t(components), 0.0);
        if (a.bufferView < 0)
            return out;  // all zeros, as the glTF specification says
        const tinygltf::BufferView& view = model_.bufferViews.at(size_t(a.bufferView));
        const tinygltf::Buffer& buffer = model_.buffers.at(size_t(view.buffer));
        const int componentSize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
        if (componentSize <= 0)
            Error(std::string(what) + " accessor has an unknown component type");
        const size_t elementSize = size_t(componentSize) * size_t(components);
        const size_t stride = view.byteStride ? view.byteStride : elementSize;
        const size_t start = view.byteOffset + a.byteOffset;
        if (a.count > 0 &&
            (start + stride * (a.count - 1) + elementSize > buffer.data.size() ||
             start + stride * (a.count - 1) + elementSize > view.byteOffset + view.byteLength))
            Error(std::string(what) + " accessor reads past the end of its buffer");
        for (size_t e = 0; e < a.count; ++e)
            for (int c = 0; c < components; ++c) {
                const unsigned char* p =
                    buffer.data.data() + start + e * stride + size_t(c * componentSize);
                double v = 0.0;
                switch (a.componentType) {
                    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                        float f;
                        std::memcpy(&f, p, 4);
                        v = f;
                        break;
                    }
                    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                        v = *p;
                        break;
                    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                        uint16_t u;
                        std::memcpy(&u, p, 2);
                        v = u;
                        break;
                    }
                    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
                        uint32_t u;
                        std::memcpy(&u, p, 4);
                        v = u;
                        break;
                    }
                    default:
                        Error(std::string(what) +
                              " accessor's component type is not float or unsigned");
                }
                out[e * size_t(components) + size_t(c)] = v;
            }
        return out;
    }

    void AppendMesh(const tinygltf::Mesh& m, const glm::dmat4& world) {
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
        for (const tinygltf::Primitive& prim : m.primitives) {
            if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
                Warn("a primitive of mesh " + Quoted(m.name) +
                     " is not TRIANGLES (points, lines, strips or fans); skipped");
                continue;
            }
            const auto position = prim.attributes.find("POSITION");
            if (position == prim.attributes.end()) {
                Warn("a primitive of mesh " + Quoted(m.name) + " has no POSITION; skipped");
                continue;
            }
            const std::vector<double> p = ReadAccessor(position->second, 3, "POSITION");
            const size_t count = p.size() / 3;
            std::vector<double> n;
            if (const auto normal = prim.attributes.find("NORMAL"); normal != prim.attributes.end())
                n = ReadAccessor(normal->second, 3, "NORMAL");
            std::vector<double> indices;
            if (prim.indices >= 0) {
                indices = ReadAccessor(prim.indices, 1, "indices");
            } else {
                for (size_t k = 0; k < count; ++k)
                    indices.push_back(double(k));
            }
            const uint32_t base = uint32_t(mesh_.positions.size());
            const int normalBase = int(mesh_.normals.size());
            for (size_t k = 0; k < count; ++k) {
                const glm::dvec4 q = world * glm::dvec4(p[3 * k], p[3 * k + 1], p[3 * k + 2], 1.0);
                mesh_.positions.emplace_back(glm::vec3(q));
                if (!n.empty()) {
                    const glm::dvec3 nn =
                        normalMatrix * glm::dvec3(n[3 * k], n[3 * k + 1], n[3 * k + 2]);
                    const double len = glm::length(nn);
                    mesh_.normals.emplace_back(len > 0.0 ? glm::vec3(nn / len) : glm::vec3(0.0f));
                }
            }
            if (indices.size() % 3 != 0)
                Warn("mesh " + Quoted(m.name) +
                     ": an index count that is not a multiple of 3; "
                     "the last indices are ignored");
            // A mirroring transform flips the winding: keep the front faces in front.
            const bool flip = glm::determinant(glm::dmat3(world)) < 0.0;
            for (size_t t = 0; t + 2 < indices.size(); t += 3) {
                glm::uvec3 tri{uint32_t(indices[t]), uint32_t(indices[t + 1]),
                               uint32_t(indices[t + 2])};
                if (tri.x >= count || tri.y >= count || tri.z >= count)
                    Error("mesh " + Quoted(m.name) + " has an index past its vertices");
                if (flip)
                    std::swap(tri.y, tri.z);
                triangleNormals_.push_back(n.empty() ? glm::ivec3(-1)
                                                     : glm::ivec3(tri) + normalBase);
                mesh_.triangles.push_back(tri + base);
            }
        }
    }

    std::string path_;
    const tinygltf::Model& model_;
    std::vector<std::string>* warnings_;
    bool strict_;
    TriangleMesh mesh_;
    std::vector<glm::ivec3> triangleNormals_;  // per triangle, -1 where its primitive had none
};

}  // namespace

TriangleMesh LoadGltf(const std::string& path, std::vector<std::string>* warnings,
                      const ObjLoadOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw SceneError(
            FormatDiagnostic(path, 1, 1, "error", "cannot open glTF file " + Quoted(path)));
    char magic[4] = {};
    in.read(magic, 4);
    const bool binary = in.gcount() == 4 && std::memcmp(magic, "glTF", 4) == 0;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&IgnoreImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                           : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok) {
        while (!err.empty() && err.back() == '\n')
            err.pop_back();
        throw SceneError(FormatDiagnostic(path, 1, 1, "error",
                                          "cannot read glTF file: " + (err.empty() ? warn : err)));
    }
    return GltfReader(path, model, warnings, options.strict).Read();
}

TriangleMesh LoadMeshFile(const std::string& path, std::vector<std::string>* warnings,
                          const ObjLoadOptions& options) {
    const std::string lower = Lower(path);
    const auto endsWith = [&](const char* ext) {
        const size_t n = std::strlen(ext);
        return lower.size() >= n && lower.compare(lower.size() - n, n, ext) == 0;
    };
    if (endsWith(".gltf") || endsWith(".glb"))
        return LoadGltf(path, warnings, options);
    return LoadObj(path, warnings, options);
}

}  // namespace aperture
