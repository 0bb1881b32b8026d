// The material-sort bin (kWfBin*, wf_types.h) of a path's next vertex, for extend (wf_sort.glsl
// sorts by it). Include after lib/scene.glsl and lib/trace.glsl.
#ifndef APERTURE_WF_MATERIAL_BIN_GLSL
#define APERTURE_WF_MATERIAL_BIN_GLSL

#include "lib/medium.glsl"

// The branch shade takes for a path at distance t of `shape` (kNoHit: a miss) with the
// medium it travels in (kNoMedium: none). Mirrors the order of shade's tests: medium first,
// then miss, emitter, and the material's lobes (diffuse.a = P(mirror), specular.a =
// P(mirror) + P(dielectric), phong.a = exponent, lobe.x = P(Phong | remainder)).
uint MaterialBin(float t, uint shape, uint medium) {
    if (medium != kNoMedium) return kWfBinMedium;
    if (t == kNoHit) return kWfBinMiss;
    uvec4 info = PlacedShape(shape).info;
    if (info.z != kNoEmitter) return kWfBinEmitter;
    GpuMaterial m = PlacedMaterial(info.y);
    if (m.specular.a <= 0.0) return m.phong.a > 0.0 && m.lobe.x > 0.0 ? kWfBinPhong : kWfBinDiffuse;
    if (m.diffuse.a >= 1.0) return kWfBinMirror;
    if (m.diffuse.a <= 0.0 && m.specular.a >= 1.0) return kWfBinGlass;
    return kWfBinMixed;
}

#endif
