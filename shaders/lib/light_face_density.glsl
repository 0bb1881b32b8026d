// What MIS at a later emitter hit can take from the light sample drawn at the same reference
// point instead of computing it again (lib/light_sampling.glsl fills it, the path state keeps
// it): where NEE sampled a box face by its spherical rectangle, its density per solid angle (the
// emitter's choice included) is one constant over the face, the value LightHitPdf computes, by
// the same arithmetic, for any direction to that face. The MIS side was 15% of an NVIDIA H100's
// time with --light-sampling solid-angle (bench/results/h100_2026-12-25_sampler_cost).
#ifndef APERTURE_LIGHT_FACE_DENSITY_GLSL
#define APERTURE_LIGHT_FACE_DENSITY_GLSL

#include "shared/spec_constants.h"

// Off, nothing is kept: CPU devices (tracer/kernels/kernel_features.h, LightDensityReusePays)
// and the wavefront, whose kernels do not keep it between them; the renderers always set it.
// On by default for the GLSL tests (validation/box_face_sampling_test.cpp).
layout(constant_id = kSpecReuseLightDensity) const bool kReuseLightDensity = true;

const uint kNoLightFace = 0xffffffffu;

struct LightFaceDensity {
    uint face;  // LightFaceKey of the sampled face; kNoLightFace where there is no constant
    float pdf;
};

uint LightFaceKey(uint emitter, uint face) { return emitter * 8u + face; }

LightFaceDensity NoLightFaceDensity() { return LightFaceDensity(kNoLightFace, 0.0); }

// What a vertex keeps for the next: r, or nothing where reuse is off.
LightFaceDensity KeptLightFaceDensity(LightFaceDensity r) { return kReuseLightDensity ? r : NoLightFaceDensity(); }

#endif
