#include "tracer/testing/mesh_generator.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace aperture {
namespace {

// Deterministic value in [-1, 1) from two integers (a small integer hash).
float Hash(uint32_t a, uint32_t b) {
    uint32_t h = a * 0x9E3779B1u ^ (b + 0x7F4A7C15u) * 0x85EBCA77u;
    h ^= h >> 15;
    h *= 0x2C1B3C6Du;
    h ^= h >> 12;
    h *= 0x297A2D39u;
    h ^= h >> 15;
    return float(h >> 8) / float(1u << 23) - 1.0f;
}

}  // namespace

TriangleMesh MakeBumpySphere(const BumpySphereOptions& o) {
    if (o.rings < 2 || o.segments < 3)
        throw std::invalid_argument("MakeBumpySphere: too few rings or segments");
    TriangleMesh mesh;
    const float pi = 3.14159265358979f;
    const float edge = 2.0f * pi * o.radius / float(o.segments);
    const auto vertex = [&](glm::vec3 dir, uint32_t id) {
        // Smooth bumps from low-frequency waves, plus optional per-vertex jitter.
        const float wave =
            std::sin(5.0f * dir.x + 1.3f) * std::sin(4.0f * dir.y + 0.7f) * std::sin(6.0f * dir.z);
        glm::vec3 p = dir * o.radius * (1.0f + o.bump * wave);
        if (o.jitter > 0.0f)
            p += o.jitter * edge *
                 glm::vec3(Hash(id, o.seed), Hash(id, o.seed + 1), Hash(id, o.seed + 2));
        mesh.positions.push_back(p);
        if (o.normals)
            mesh.normals.push_back(dir);
    };
    vertex({0, 1, 0}, 0);  // north pole
    for (int r = 1; r < o.rings; ++r) {
        const float theta = pi * float(r) / float(o.rings);
        for (int s = 0; s < o.segments; ++s) {
            const float phi = 2.0f * pi * float(s) / float(o.segments);
            vertex({std::sin(theta) * std::cos(phi), std::cos(theta),
                    -std::sin(theta) * std::sin(phi)},
                   uint32_t(mesh.positions.size()));
        }
    }
    vertex({0, -1, 0}, uint32_t(mesh.positions.size()));  // south pole
    const uint32_t south = uint32_t(mesh.positions.size() - 1);
    const auto ring = [&](int r, int s) {
        return uint32_t(1 + (r - 1) * o.segments + (s % o.segments));
    };
    const auto add = [&](uint32_t a, uint32_t b, uint32_t c) {
        mesh.triangles.push_back({a, b, c});
        if (o.normals)
            mesh.triangleNormals.push_back(glm::ivec3(a, b, c));
    };
    // Counter-clockwise seen from outside: phi grows towards -z, i.e. clockwise seen from +y.
    for (int s = 0; s < o.segments; ++s)
        add(0, ring(1, s), ring(1, s + 1));
    for (int r = 1; r + 1 < o.rings; ++r) {
        for (int s = 0; s < o.segments; ++s) {
            add(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1));
            add(ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
        }
    }
    for (int s = 0; s < o.segments; ++s)
        add(south, ring(o.rings - 1, s + 1), ring(o.rings - 1, s));
    return mesh;
}

BumpySphereOptions BumpySphereWithTriangles(int64_t triangles) {
    // 2 * (2 rings) * (rings - 1) = triangles.
    BumpySphereOptions o;
    o.rings = std::max(2, int(std::lround(0.5 + std::sqrt(0.25 + double(triangles) / 4.0))));
    o.segments = 2 * o.rings;
    return o;
}

void WriteObj(const TriangleMesh& mesh, const std::string& path) {
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!f)
        throw std::runtime_error("cannot write " + path);
    std::fprintf(f.get(), "# Aperture procedural mesh: %zu triangles\n", mesh.triangles.size());
    for (const glm::vec3& p : mesh.positions)
        std::fprintf(f.get(), "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
    for (const glm::vec3& n : mesh.normals)
        std::fprintf(f.get(), "vn %.6g %.6g %.6g\n", n.x, n.y, n.z);
    for (size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3 t = mesh.triangles[i] + 1u;
        if (mesh.TriangleHasNormals(i)) {
            const glm::ivec3 n = mesh.triangleNormals[i] + 1;
            std::fprintf(f.get(), "f %u//%d %u//%d %u//%d\n", t.x, n.x, t.y, n.y, t.z, n.z);
        } else {
            std::fprintf(f.get(), "f %u %u %u\n", t.x, t.y, t.z);
        }
    }
    if (std::ferror(f.get()))
        throw std::runtime_error("cannot write " + path);
}

}  // namespace aperture
