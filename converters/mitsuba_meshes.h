// Meshes for the Mitsuba 3 converter where the file cannot be handed to Mitsuba's obj plugin as
// it is: glTF meshes (Mitsuba reads OBJ, PLY and its own format) and emissive meshes, whose
// emission Mitsuba's one-sided area emitter would give only on the front.
#pragma once

#include <string>

#include "tracer/scene/obj_loader.h"

namespace aperture {

/// A UV sphere of radius 0.5 (the format's sphere) as OBJ text, kUnitSphereSegments around and
/// half as many from pole to pole, with the exact sphere normals at its vertices: under an
/// object's matrix it is the ellipsoid to the tessellation (chord sagitta 0.5 (1 - cos(pi /
/// segments)) = 1.3e-4 at 96).
constexpr int kUnitSphereSegments = 96;
std::string UnitSphereObjText();

/// The mesh as OBJ text: `v`, `vn` where the mesh has normals (faces with only some corners'
/// normals are written flat), `f`; `comment` becomes the first line.
std::string MeshToObjText(const TriangleMesh& mesh, const std::string& comment);

/// How a mesh's surface is closed, for one-sided emission.
struct MeshClosure {
    bool closed = false;   // every edge (vertices welded by position) joins exactly two
                           // triangles that run it in opposite directions
    bool outward = false;  // closed with a positive signed volume: fronts face out
};
MeshClosure AnalyzeClosure(const TriangleMesh& mesh);

/// The mesh's back faces as a mesh of their own: every triangle with its winding reversed,
/// moved back along its own geometric normal by `offset`, no shading normals. With the mesh it
/// emits on both sides in Mitsuba: a ray from behind meets the copy first, one from the front
/// the mesh, and each emits only towards its own front (so neither lights the other side).
TriangleMesh OffsetBackFaces(const TriangleMesh& mesh, float offset);

/// 1e-4 of the mesh's bounding-box diagonal: the offset of OffsetBackFaces for the converter
/// (far above float rounding at the mesh's size, far below a pixel of any converted view).
float BackFaceOffset(const TriangleMesh& mesh);

}  // namespace aperture
