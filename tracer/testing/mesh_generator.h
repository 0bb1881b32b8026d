// Procedural closed meshes for tests and benchmarks: a latitude-longitude sphere whose vertices
// are displaced by a deterministic hash, so any triangle count can be made reproducibly and
// its surface is closed (every edge shared by exactly two triangles).
#pragma once

#include <cstdint>
#include <string>

#include "tracer/scene/obj_loader.h"

namespace aperture {

struct BumpySphereOptions {
    int rings = 16;       // latitude bands (>= 2); triangles = 2 * segments * (rings - 1)
    int segments = 32;    // longitude steps (>= 3)
    float radius = 0.5f;  // mean radius (the format's unit sphere has 0.5)
    float bump = 0.1f;    // radial displacement, as a fraction of the radius (smooth bumps)
    float jitter = 0.0f;  // random per-vertex displacement, as a fraction of an edge
    uint32_t seed = 1;
    bool normals = false;  // write per-vertex shading normals (the undisplaced sphere's)
};

/// A closed, consistently wound (outward counter-clockwise) bumpy sphere.
TriangleMesh MakeBumpySphere(const BumpySphereOptions& options);

/// The rings giving about `triangles` triangles with segments = 2 * rings.
BumpySphereOptions BumpySphereWithTriangles(int64_t triangles);

/// Writes `mesh` as OBJ text (v, optional vn, f with v//vn corners); throws on I/O failure.
void WriteObj(const TriangleMesh& mesh, const std::string& path);

}  // namespace aperture
