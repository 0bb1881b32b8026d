#include "tracer/render/baked_kernel.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <optional>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "shaders/glsl_sources.h"
#include "tracer/io/atomic_file.h"
#include "tracer/vk/glsl_compiler.h"

namespace aperture {

namespace {

// Shortest text that reads back as the same float (std::to_chars), always with a '.' or an
// exponent so GLSL takes it as a float.
std::string FloatLiteral(float v) {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
    std::string s(buf, end);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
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
           ", " + Vec4(s.toWorld[2]) + "), " + UVec4(s.info) + ")";
}

std::string Vec3(const glm::vec3& v) {
    return "vec3(" + FloatLiteral(v.x) + ", " + FloatLiteral(v.y) + ", " + FloatLiteral(v.z) + ")";
}

// A cube whose transform is exactly a scale and a translation (off-diagonal entries exactly 0,
// as ROTAT 0 0 0 gives): its world box [lo, hi]. Only exact zeros qualify: a rotation by 90
// degrees leaves entries of about 4e-8 of the scale, and a slab test of the snapped box would
// then disagree with the hit point's reprojection and error bound (lib/intersect.glsl) by more
// than the ray offset, so a ray leaving the surface could hit it again.
bool AxisAlignedBox(const gpu::GpuShape& s, glm::vec3& lo, glm::vec3& hi) {
    if (s.info.x != gpu::kShapeCube) return false;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            if (r != c && (s.toWorld[r][c] != 0.0f || s.toObject[r][c] != 0.0f)) return false;
        }
        if (s.toWorld[r][r] == 0.0f) return false;
        const float a = s.toWorld[r].w - 0.5f * std::abs(s.toWorld[r][r]);
        const float b = s.toWorld[r].w + 0.5f * std::abs(s.toWorld[r][r]);
        lo[r] = a;
        hi[r] = b;
    }
    return true;
}

std::string EmitterLiteral(const gpu::GpuEmitter& e) {
    return "GpuEmitter(" + UVec4(e.info) + ", " + Vec4(e.faceCdf0) + ", " + Vec4(e.faceCdf1) + ", " +
           Vec4(e.selectCdf) + ")";
}

// FNV-1a, 64 bits: a cache key, not a security measure.
uint64_t Hash(const std::string& text) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    return h;
}

std::filesystem::path CacheDir() {
    if (const char* dir = std::getenv("APERTURE_CACHE_DIR"); dir && *dir) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
        return std::filesystem::path(xdg) / "aperture";
    }
    if (const char* home = std::getenv("HOME"); home && *home) {
        return std::filesystem::path(home) / ".cache" / "aperture";
    }
    return {};
}

std::optional<std::string> EmbeddedSource(const std::string& path) {
    for (const shaders::EmbeddedFile& f : shaders::kGlslSources) {
        if (path == f.path) return std::string(f.text);
    }
    return std::nullopt;
}

std::vector<uint32_t> ReadSpirv(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < 20 || bytes.size() % 4 != 0) return {};
    std::vector<uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    if (words[0] != 0x07230203u) return {};  // not SPIR-V: a damaged file is compiled again
    return words;
}

}  // namespace

bool CanBake(const GpuSceneData& scene, std::string* why) {
    auto no = [&](const std::string& reason) {
        if (why) *why = reason;
        return false;
    };
    if (!scene.meshes->triangles.empty()) return no("the scene has triangle meshes");
    if (scene.shapes.size() > kMaxBakedShapes) {
        return no("the scene has " + std::to_string(scene.shapes.size()) + " shapes (at most " +
                  std::to_string(kMaxBakedShapes) + " are baked)");
    }
    if (scene.shapes.empty()) return no("the scene has no shapes");
    for (const auto& s : scene.shapes) {
        for (int r = 0; r < 3; ++r) {
            if (!Finite(s.toObject[r]) || !Finite(s.toWorld[r])) return no("a transform is not finite");
        }
    }
    return true;
}

std::string BakedSceneGlsl(const GpuSceneData& scene) {
    std::ostringstream out;
    out << "// Generated by tracer/render/baked_kernel.cpp from the scene.\n";
    out << "const uint kBakedShapeCount = " << scene.shapes.size() << "u;\n";
    out << "const uint kBakedEmitterCount = " << scene.emitters.size() << "u;\n";
    for (size_t i = 0; i < scene.shapes.size(); ++i) {
        out << "const GpuShape kBakedShape" << i << " = " << ShapeLiteral(scene.shapes[i]) << ";\n";
    }
    // Written out shape by shape: the compiler sees each shape as a constant. Axis-aligned
    // boxes are world-space slab tests sharing one 1 / d per ray, with no transform.
    std::vector<std::string> tests;
    for (size_t i = 0; i < scene.shapes.size(); ++i) {
        glm::vec3 lo, hi;
        tests.push_back(AxisAlignedBox(scene.shapes[i], lo, hi)
                            ? "IntersectSlabs(o, inv, " + Vec3(lo) + ", " + Vec3(hi) + ", 0.0, "
                            : "IntersectShape(kBakedShape" + std::to_string(i) + ", o, d, 0.0, ");
    }
    out << "void BakedNearest(vec3 o, vec3 d, inout float tBest, inout uint hitShape) {\n"
           "    vec3 inv = SlabInverse(d);\n"
           "    float t;\n";
    for (size_t i = 0; i < scene.shapes.size(); ++i) {
        out << "    t = " << tests[i] << "tBest);\n"
            << "    if (t < tBest) { tBest = t; hitShape = " << i << "u; }\n";
    }
    out << "}\n";
    out << "bool BakedOccluded(vec3 o, vec3 d, float tMax) {\n"
           "    vec3 inv = SlabInverse(d);\n";
    for (size_t i = 0; i < scene.shapes.size(); ++i) {
        out << "    if (" << tests[i] << "tMax) < tMax) return true;\n";
    }
    out << "    return false;\n}\n";
    return out.str();
}

std::string BakedEmittersGlsl(const GpuSceneData& scene) {
    std::ostringstream out;
    out << "// Generated by tracer/render/baked_kernel.cpp from the scene.\n";
    // Only a single emitter is baked: its index is then a constant wherever it is used, so
    // its record and its shape's fold into the code; with several, the index is computed and
    // a constant array would be copied into each invocation's private memory (lib/trace.glsl).
    if (scene.emitters.size() == 1 && scene.emitters[0].info.y != gpu::kShapeMesh) {
        const gpu::GpuEmitter& e = scene.emitters[0];
        out << "#define APERTURE_BAKED_ONE_EMITTER 1\n";
        out << "const GpuEmitter kBakedEmitter = " << EmitterLiteral(e) << ";\n";
        out << "const GpuShape kBakedEmitterShape = " << ShapeLiteral(scene.shapes.at(e.info.x)) << ";\n";
    }
    return out.str();
}

std::vector<uint32_t> BakedKernel(const GpuSceneData& scene, double* compileSeconds) {
    return BakedKernel(scene, "path_trace.comp", compileSeconds);
}

std::vector<uint32_t> BakedKernel(const GpuSceneData& scene, const std::string& source,
                                  double* compileSeconds) {
    std::string why;
    if (!CanBake(scene, &why)) throw std::runtime_error("cannot bake the scene into the kernel: " + why);
    const std::string baked = BakedSceneGlsl(scene);
    const std::string bakedEmitters = BakedEmittersGlsl(scene);
    const std::optional<std::string> main = EmbeddedSource(source);
    if (!main) throw std::logic_error(source + " is not embedded");
    // The key covers the generated constants and every embedded source, so a new build with
    // changed shaders never picks up an old kernel.
    std::string keyText = source + "\n" + baked + bakedEmitters;
    for (const shaders::EmbeddedFile& f : shaders::kGlslSources) keyText += f.text;
    char key[17];
    std::snprintf(key, sizeof(key), "%016llx", static_cast<unsigned long long>(Hash(keyText)));

    static std::mutex mutex;
    static std::map<std::string, std::vector<uint32_t>> memory;
    std::lock_guard<std::mutex> lock(mutex);
    if (compileSeconds) *compileSeconds = 0.0;
    if (auto it = memory.find(key); it != memory.end()) return it->second;
    const std::filesystem::path dir = CacheDir();
    const std::filesystem::path file = dir.empty() ? "" : dir / "kernels" / (std::string(key) + ".spv");
    if (!file.empty()) {
        if (std::vector<uint32_t> spirv = ReadSpirv(file); !spirv.empty()) {
            return memory[key] = std::move(spirv);
        }
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<uint32_t> spirv = vk::CompileGlslCompute(
        *main, source + " (baked)", "#define APERTURE_BAKED 1\n",
        [&](const std::string& name) -> std::optional<std::string> {
            if (name == "baked_scene.glsl") return baked;
            if (name == "baked_emitters.glsl") return bakedEmitters;
            return EmbeddedSource(name);
        });
    if (compileSeconds) {
        *compileSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    if (!file.empty()) {
        // A cache that cannot be written (read-only home, full disk) only costs a recompile.
        try {
            WriteFileAtomically(file.string(), [&](const std::string& tmp) {
                std::ofstream out(tmp, std::ios::binary);
                out.write(reinterpret_cast<const char*>(spirv.data()),
                          std::streamsize(spirv.size() * sizeof(uint32_t)));
                if (!out) throw std::runtime_error("cannot write " + tmp);
            });
        } catch (const std::exception&) {
        }
    }
    return memory[key] = std::move(spirv);
}

}  // namespace aperture
