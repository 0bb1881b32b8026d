#include "tracer/kernels/baked_kernel.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "shaders/shared_glsl_sources.h"
#include "tracer/io/atomic_file.h"
#include "tracer/vk/glsl_compiler.h"

namespace aperture {

namespace {

// Shortest text that reads back as the same float (std::to_chars), always with a '.' or an
// exponent so GLSL takes it as a float. GLSL has no literal for an infinity or a NaN (RGB x
// EMITTANCE past the float range makes one), so those are written as divisions the compiler
// folds: bit casts are not constant expressions to glslang, and the emitters are constants.
std::string FloatLiteral(float v) {
    if (std::isnan(v))
        return "(0.0 / 0.0)";
    if (std::isinf(v))
        return v > 0.0f ? "(1.0 / 0.0)" : "(-1.0 / 0.0)";
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
    std::string s(buf, end);
    if (s.find_first_of(".e") == std::string::npos)
        s += ".0";
    return s;
}

std::string Vec4(const glm::vec4& v) {
    return "vec4(" + FloatLiteral(v.x) + ", " + FloatLiteral(v.y) + ", " + FloatLiteral(v.z) +
           ", " + FloatLiteral(v.w) + ")";
}

std::string UVec4(const glm::uvec4& v) {
    return "uvec4(" + std::to_string(v.x) + "u, " + std::to_string(v.y) + "u, " +
           std::to_string(v.z) + "u, " + std::to_string(v.w) + "u)";
}

bool Finite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

std::string ShapeLiteral(const gpu::GpuShape& s) {
    return "GpuShape(vec4[3](" + Vec4(s.toObject[0]) + ", " + Vec4(s.toObject[1]) + ", " +
           Vec4(s.toObject[2]) + "), vec4[3](" + Vec4(s.toWorld[0]) + ", " + Vec4(s.toWorld[1]) +
           ", " + Vec4(s.toWorld[2]) + "), " + UVec4(s.info) + ", " + Vec4(s.worldLo) + ", " +
           Vec4(s.worldHi) + ")";
}

std::string MaterialLiteral(const gpu::GpuMaterial& m) {
    return "GpuMaterial(" + Vec4(m.diffuse) + ", " + Vec4(m.specular) + ", " + Vec4(m.phong) +
           ", " + Vec4(m.emission) + ", " + Vec4(m.lobe) + ", " + Vec4(m.medium) + ")";
}

std::string EmitterLiteral(const gpu::GpuEmitter& e) {
    return "GpuEmitter(" + UVec4(e.info) + ", " + Vec4(e.faceCdf0) + ", " + Vec4(e.faceCdf1) +
           ", " + Vec4(e.selectCdf) + ")";
}

// FNV-1a, 64 bits: a cache key, not a security measure.
uint64_t Hash(const std::string& text) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text)
        h = (h ^ c) * 1099511628211ull;
    return h;
}

std::filesystem::path CacheDir() {
    if (const char* dir = std::getenv("APERTURE_CACHE_DIR"); dir && *dir)
        return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
        return std::filesystem::path(xdg) / "aperture";
    }
    if (const char* home = std::getenv("HOME"); home && *home) {
        return std::filesystem::path(home) / ".cache" / "aperture";
    }
    return {};
}

// The kernel's own files first, then the shared path step's.
std::optional<std::string> EmbeddedSource(std::span<const EmbeddedFile> sources,
                                          const std::string& path) {
    for (std::span<const EmbeddedFile> table :
         {sources, std::span<const EmbeddedFile>(shaders::kSharedGlslSources)}) {
        for (const EmbeddedFile& f : table) {
            if (path == f.path)
                return std::string(f.text);
        }
    }
    return std::nullopt;
}

std::vector<uint32_t> ReadSpirv(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return {};
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < 20 || bytes.size() % 4 != 0)
        return {};
    std::vector<uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    if (words[0] != 0x07230203u)
        return {};  // not SPIR-V: a damaged file is compiled again
    return words;
}

}  // namespace

bool CanBake(const GpuSceneData& scene, std::string* why) {
    auto no = [&](const std::string& reason) {
        if (why)
            *why = reason;
        return false;
    };
    if (!scene.meshes->triangles.empty())
        return no("the scene has triangle meshes");
    if (scene.shapes.size() > kMaxBakedShapes) {
        return no("the scene has " + std::to_string(scene.shapes.size()) + " shapes (at most " +
                  std::to_string(kMaxBakedShapes) + " are baked)");
    }
    if (scene.shapes.empty())
        return no("the scene has no shapes");
    for (const auto& s : scene.shapes) {
        for (int r = 0; r < 3; ++r) {
            if (!Finite(s.toObject[r]) || !Finite(s.toWorld[r]))
                return no("a transform is not finite");
        }
    }
    return true;
}

bool RecordSelectsPay(VkPhysicalDeviceType device) {
    return device == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

std::string BakedSceneGlsl(const GpuSceneData& scene, bool recordSelects) {
    std::ostringstream out;
    out << "// Generated by tracer/kernels/baked_kernel.cpp from the scene.\n";
    out << "const uint kBakedShapeCount = " << scene.shapes.size() << "u;\n";
    out << "const uint kBakedEmitterCount = " << scene.emitters.size() << "u;\n";
    for (size_t i = 0; i < scene.shapes.size(); ++i) {
        out << "const GpuShape kBakedShape" << i << " = " << ShapeLiteral(scene.shapes[i]) << ";\n";
    }
    // Written out shape by shape: the compiler sees each shape as a constant. World-slab
    // cubes and world spheres (lib/intersect.glsl, SetWorldTest) share the ray's reciprocal
    // and 1 / dot(d, d), computed once: the same arithmetic as IntersectShape's, so the bits
    // match the specialised kernel's.
    auto world = [&](size_t i) { return scene.shapes[i].worldLo.w != 0.0f; };
    auto sphere = [&](size_t i) { return scene.shapes[i].info.x == gpu::kShapeSphere; };
    bool anySlab = false, anySphere = false;
    for (size_t i = 0; i < scene.shapes.size(); ++i) {
        anySlab |= world(i) && !sphere(i);
        anySphere |= world(i) && sphere(i);
    }
    auto test = [&](size_t i, const char* tMax) {
        const std::string k = "kBakedShape" + std::to_string(i);
        if (world(i) && sphere(i)) {
            return "IntersectWorldSphere(" + k + ".worldLo.xyz, " + k +
                   ".worldHi.x, o, d, dd, invDd, 0.0, " + tMax + ")";
        }
        if (world(i)) {
            return "IntersectSlabs(" + k + ".worldLo.xyz, " + k + ".worldHi.xyz, o, inv, 0.0, " +
                   tMax + ")";
        }
        return "IntersectShape(" + k + ", o, d, 0.0, " + tMax + ")";
    };
    const std::string reciprocal =
        std::string(anySlab ? "    vec3 inv = SlabReciprocal(d);\n" : "") +
        (anySphere ? "    float dd = dot(d, d);\n    float invDd = 1.0 / dd;\n" : "");
    out << "void BakedNearest(vec3 o, vec3 d, inout float tBest, inout uint hitShape) {\n"
        << reciprocal << "    float t;\n";
    for (size_t i = 0; i < scene.shapes.size(); ++i) {
        out << "    t = " << test(i, "tBest") << ";\n"
            << "    if (t < tBest) { tBest = t; hitShape = " << i << "u; }\n";
    }
    out << "}\n";
    // Occluded's rays end at a point next-event estimation sampled on an emitter (lib/trace.glsl).
    // A single cube emitter cannot block its own sample: from outside only the faces the
    // point sees are sampled, and a segment ending on such a face meets the box nowhere else
    // (tMax stops 1e-4 short of it); from inside it never leaves the box. Not so a sphere:
    // area sampling picks points on its far side too, which the sphere itself must shadow.
    const bool oneCubeEmitter =
        scene.emitters.size() == 1 && scene.emitters[0].info.y == gpu::kShapeCube;
    // The hit shape's record and its material (lib/path_vertex.glsl) as selects of constants:
    // lavapipe turns a buffer read at a per-lane index into a gather of every field, which
    // costs more than the selects where there are few records (docs/notes/ceiling.md). Not constant
    // arrays: indexed at run time, those are copied into each invocation's private memory.
    if (recordSelects && scene.shapes.size() <= kMaxSelectedRecords) {
        out << "#define APERTURE_BAKED_SHAPE_RECORDS 1\n";
        out << "GpuShape BakedShapeAt(uint i) {\n    GpuShape s = kBakedShape0;\n";
        for (size_t i = 1; i < scene.shapes.size(); ++i)
            out << "    if (i == " << i << "u) s = kBakedShape" << i << ";\n";
        out << "    return s;\n}\n";
    }
    bool materialsFinite = !scene.materials.empty();
    for (const gpu::GpuMaterial& m : scene.materials) {
        materialsFinite &= Finite(m.diffuse) && Finite(m.specular) && Finite(m.phong) &&
                           Finite(m.emission) && Finite(m.lobe) && Finite(m.medium);
    }
    if (recordSelects && materialsFinite && scene.materials.size() <= kMaxSelectedRecords) {
        out << "#define APERTURE_BAKED_MATERIAL_RECORDS 1\n";
        out << "GpuMaterial BakedMaterialAt(uint i) {\n    GpuMaterial m = "
            << MaterialLiteral(scene.materials[0]) << ";\n";
        for (size_t i = 1; i < scene.materials.size(); ++i)
            out << "    if (i == " << i << "u) m = " << MaterialLiteral(scene.materials[i])
                << ";\n";
        out << "    return m;\n}\n";
    }
    // Any blocker ends the test, so the cheapest tests come first: world slabs, then world
    // spheres, then the object-space tests (the answer does not depend on the order).
    out << "bool BakedOccluded(vec3 o, vec3 d, float tMax) {\n" << reciprocal;
    auto rank = [&](size_t i) { return world(i) ? (sphere(i) ? 1 : 0) : 2; };
    for (int r = 0; r < 3; ++r) {
        for (size_t i = 0; i < scene.shapes.size(); ++i) {
            if (rank(i) != r || (oneCubeEmitter && i == scene.emitters[0].info.x))
                continue;
            if (world(i) && sphere(i)) {  // any hit: no root needed (SegmentMeetsWorldSphere)
                const std::string k = "kBakedShape" + std::to_string(i);
                out << "    if (SegmentMeetsWorldSphere(" << k << ".worldLo.xyz, " << k
                    << ".worldHi.x, o, d, invDd, tMax)) return true;\n";
            } else {
                out << "    if (" << test(i, "tMax") << " < tMax) return true;\n";
            }
        }
    }
    out << "    return false;\n}\n";
    return out.str();
}

std::string BakedEmittersGlsl(const GpuSceneData& scene) {
    std::ostringstream out;
    out << "// Generated by tracer/kernels/baked_kernel.cpp from the scene.\n";
    // Only a single emitter is baked: its index is then a constant wherever it is used, so
    // its record and its shape's fold into the code; with several, the index is computed and
    // a constant array would be copied into each invocation's private memory (lib/trace.glsl).
    if (scene.emitters.size() == 1 && scene.emitters[0].info.y != gpu::kShapeMesh) {
        const gpu::GpuEmitter& e = scene.emitters[0];
        out << "#define APERTURE_BAKED_ONE_EMITTER 1\n";
        out << "const GpuEmitter kBakedEmitter = " << EmitterLiteral(e) << ";\n";
        out << "const GpuShape kBakedEmitterShape = " << ShapeLiteral(scene.shapes.at(e.info.x))
            << ";\n";
    }
    return out.str();
}

std::vector<uint32_t> BakedKernel(const GpuSceneData& scene, std::span<const EmbeddedFile> sources,
                                  const std::string& source, double* compileSeconds,
                                  bool recordSelects) {
    std::string why;
    if (!CanBake(scene, &why))
        throw std::runtime_error("cannot bake the scene into the kernel: " + why);
    const std::string baked = BakedSceneGlsl(scene, recordSelects);
    const std::string bakedEmitters = BakedEmittersGlsl(scene);
    const std::optional<std::string> main = EmbeddedSource(sources, source);
    if (!main)
        throw std::logic_error(source + " is not embedded");
    // The key covers the generated constants and every embedded source, so a new build with
    // changed shaders never picks up an old kernel.
    std::string keyText = source + "\n" + baked + bakedEmitters;
    for (const EmbeddedFile& f : sources)
        keyText += f.text;
    for (const EmbeddedFile& f : shaders::kSharedGlslSources)
        keyText += f.text;
    char key[17];
    std::snprintf(key, sizeof(key), "%016llx", static_cast<unsigned long long>(Hash(keyText)));

    static std::mutex mutex;
    static std::map<std::string, std::vector<uint32_t>> memory;
    std::lock_guard<std::mutex> lock(mutex);
    if (compileSeconds)
        *compileSeconds = 0.0;
    if (auto it = memory.find(key); it != memory.end())
        return it->second;
    const std::filesystem::path dir = CacheDir();
    const std::filesystem::path file =
        dir.empty() ? "" : dir / "kernels" / (std::string(key) + ".spv");
    if (!file.empty()) {
        if (std::vector<uint32_t> spirv = ReadSpirv(file); !spirv.empty()) {
            return memory[key] = std::move(spirv);
        }
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<uint32_t> spirv =
        vk::CompileGlslCompute(*main, source + " (baked)", "#define APERTURE_BAKED 1\n",
                               [&](const std::string& name) -> std::optional<std::string> {
                                   if (name == "baked_scene.glsl")
                                       return baked;
                                   if (name == "baked_emitters.glsl")
                                       return bakedEmitters;
                                   return EmbeddedSource(sources, name);
                               });
    if (compileSeconds) {
        *compileSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if (!file.empty()) {
        // A cache that cannot be written (read-only home, full disk) only costs a recompile.
        try {
            WriteFileAtomically(file.string(), [&](const std::string& tmp) {
                std::ofstream out(tmp, std::ios::binary);
                out.write(reinterpret_cast<const char*>(spirv.data()),
                          std::streamsize(spirv.size() * sizeof(uint32_t)));
                if (!out)
                    throw std::runtime_error("cannot write " + tmp);
            });
        } catch (const std::exception&) {
        }
    }
    return memory[key] = std::move(spirv);
}

}  // namespace aperture
