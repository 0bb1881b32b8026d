#include "converters/mitsuba_meshes.h"

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include "converters/scene_mapping.h"

namespace aperture {

std::string MeshToObjText(const TriangleMesh& mesh, const std::string& comment) {
    std::ostringstream out;
    out << "# " << comment << "\n";
    for (const glm::vec3& p : mesh.positions)
        out << "v " << Num(p.x) << " " << Num(p.y) << " " << Num(p.z) << "\n";
    for (const glm::vec3& n : mesh.normals)
        out << "vn " << Num(n.x) << " " << Num(n.y) << " " << Num(n.z) << "\n";
    for (size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3 t = mesh.triangles[i] + glm::uvec3(1);
        out << "f";
        for (int c = 0; c < 3; ++c) {
            out << " " << t[c];
            // The tracer shades a face with normals only where every corner has one.
            if (mesh.TriangleHasNormals(i))
                out << "//" << mesh.triangleNormals[i][c] + 1;
        }
        out << "\n";
    }
    return out.str();
}

MeshClosure AnalyzeClosure(const TriangleMesh& mesh) {
    // Weld by exact position: exporters split vertices at seams of normals or UVs.
    std::map<std::array<float, 3>, unsigned> ids;
    std::vector<unsigned> welded(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        welded[i] =
            ids.emplace(std::array<float, 3>{p.x, p.y, p.z}, unsigned(ids.size())).first->second;
    }
    std::map<std::pair<unsigned, unsigned>, int> directed;
    double volume = 0.0;
    for (const glm::uvec3& t : mesh.triangles) {
        for (int c = 0; c < 3; ++c)
            ++directed[{welded[t[c]], welded[t[(c + 1) % 3]]}];
        const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    MeshClosure result;
    result.closed = !directed.empty();
    for (const auto& [edge, count] : directed) {
        if (edge.first == edge.second)
            continue;  // a degenerate triangle's edge bounds nothing
        const auto back = directed.find({edge.second, edge.first});
        if (count != 1 || back == directed.end() || back->second != 1) {
            result.closed = false;
            break;
        }
    }
    result.outward = result.closed && volume > 0.0;
    return result;
}

TriangleMesh OffsetBackFaces(const TriangleMesh& mesh, float offset) {
    TriangleMesh back;
    back.positions.reserve(3 * mesh.triangles.size());
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
        const glm::vec3 n = glm::cross(b - a, c - a);
        const float length = glm::length(n);
        if (!(length > 0.0f))
            continue;  // no area, no emission
        const glm::vec3 shift = -offset / length * n;
        const unsigned base = unsigned(back.positions.size());
        back.positions.insert(back.positions.end(), {a + shift, b + shift, c + shift});
        back.triangles.push_back({base, base + 2, base + 1});  // reversed: faces backwards
    }
    return back;
}

float BackFaceOffset(const TriangleMesh& mesh) {
    if (mesh.positions.empty())
        return 0.0f;
    glm::vec3 lo = mesh.positions[0], hi = lo;
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return 1e-4f * glm::length(hi - lo);
}

std::string UnitSphereObjText() {
    constexpr double kPi = 3.14159265358979323846;
    const int nu = kUnitSphereSegments, nv = kUnitSphereSegments / 2;
    std::ostringstream out;
    out << "# sphere of radius 0.5, " << nu << " x " << nv
        << " segments, written by `aperture convert --to mitsuba`\n";
    for (int j = 0; j <= nv; ++j) {
        const double theta = kPi * j / nv;
        for (int i = 0; i < nu; ++i) {
            const double phi = 2.0 * kPi * i / nu;
            const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                               std::sin(theta) * std::sin(phi));
            out << "v " << Num(0.5 * n.x) << " " << Num(0.5 * n.y) << " " << Num(0.5 * n.z) << "\n"
                << "vn " << Num(n.x) << " " << Num(n.y) << " " << Num(n.z) << "\n";
        }
    }
    auto index = [&](int i, int j) { return std::to_string(j * nu + (i % nu) + 1); };
    auto vertex = [&](int i, int j) { return index(i, j) + "//" + index(i, j); };
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            // Outward winding; the poles' degenerate halves are left out.
            if (j > 0)
                out << "f " << vertex(i, j) << " " << vertex(i + 1, j) << " " << vertex(i, j + 1)
                    << "\n";
            if (j + 1 < nv) {
                out << "f " << vertex(i + 1, j) << " " << vertex(i + 1, j + 1) << " "
                    << vertex(i, j + 1) << "\n";
            }
        }
    }
    return out.str();
}

}  // namespace aperture
