// The material-sort bin (kWfBin*, wf_types.h) of a path's next vertex, for extend (wf_sort.glsl
// sorts by it).
#ifndef APERTURE_WF_MATERIAL_BIN_GLSL
#define APERTURE_WF_MATERIAL_BIN_GLSL

#include "wf_common.glsl"  // kWfBin*
#include "lib/scene.glsl"  // PlacedShape, PlacedMaterial
#include "lib/medium.glsl"

// The branch shade takes for a path at distance t of `shape` (kNoHit: a miss) with the
// medium it travels in (kNoMedium: none). Mirrors the order of shade's tests: medium first,
// then miss, emitter, and the material's lobes.
uint MaterialBin(float t, uint shape, uint medium) {
    if (medium != kNoMedium) return kWfBinMedium;
    if (t == kNoHit) return kWfBinMiss;
    uvec4 info = PlacedShape(shape).info;
    if (info.z != kNoEmitter) return kWfBinEmitter;
    GpuMaterial m = PlacedMaterial(info.y);
    float mirror = MirrorProbability(m), specular = MirrorOrDielectricProbability(m);
    if (specular <= 0.0) return PhongExponent(m) > 0.0 && PhongLobeProbability(m) > 0.0 ? kWfBinPhong : kWfBinDiffuse;
    if (mirror >= 1.0) return kWfBinMirror;
    if (mirror <= 0.0 && specular >= 1.0) return kWfBinGlass;
    return kWfBinMixed;
}

#endif
