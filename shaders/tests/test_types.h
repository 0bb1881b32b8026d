// Layout shared by the GLSL test kernels (shaders/tests/*.comp) and the C++ harness
// (validation/glsl_harness.h). Every test kernel binds: 0 inputs (vec4[]), 1 outputs
// (vec4[]), 2 materials or shapes, 3 emitters; unused bindings get a dummy buffer.
#ifndef APERTURE_TEST_TYPES_H
#define APERTURE_TEST_TYPES_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace aperture::gpu {
#define APERTURE_TEST_CONST constexpr uint32_t
#else
#define APERTURE_TEST_CONST const uint
#endif

APERTURE_TEST_CONST kTestWorkgroupSize = 64;
APERTURE_TEST_CONST kTestBindings = 4;

// Modes of sampling_eval.comp.
APERTURE_TEST_CONST kModeConcentricDisk = 0;
APERTURE_TEST_CONST kModeCosineHemisphere = 1;
APERTURE_TEST_CONST kModeUniformSphere = 2;
APERTURE_TEST_CONST kModePhongLobe = 3;       // params[0].x: exponent
APERTURE_TEST_CONST kModeFrame = 4;           // inputs[i].xyz: normal; outputs 3 columns
APERTURE_TEST_CONST kModeRandom = 5;          // NextRand4 as the megakernel seeds it
APERTURE_TEST_CONST kModePowerHeuristic = 6;  // inputs[i].xy: pdfs

// Modes of bsdf_eval.comp (material index info.w; params[0].xyz: wo, params[1].xyz: n).
APERTURE_TEST_CONST kModeSampleRemainder = 0;  // outputs 2 per sample: (wi, ok), (f, pdf)
APERTURE_TEST_CONST kModeEvalRemainder =
    1;                                 // inputs 2 per item: wo, wi; outputs (f, pdf), reversed
APERTURE_TEST_CONST kModeFresnel = 2;  // inputs[i].xy: (cosI, eta); outputs[i].x: R

// Modes of emitter_eval.comp (emitter count info.w; params[0].xyz: viewpoint, params[0].w:
// kLightSampling*, lib/light_sampling.glsl).
APERTURE_TEST_CONST kModeSampleEmitter = 0;  // outputs (position, pdfArea), (normal, emitter)
APERTURE_TEST_CONST kModeEmitterHit =
    1;  // inputs[i].xyz: direction; outputs (pdfArea, t, cos, emitter or -1), (selection prob, 0,
        // 0, 0) (solid-angle: pdfArea = the emitter's solid-angle density * cos / t^2)
APERTURE_TEST_CONST kModeContributionProbability =
    2;  // item e: (P(choose e) at the viewpoint, 0, 0, 0)
APERTURE_TEST_CONST kModeRectangleSolidAngle =
    3;  // inputs[i]: (viewpoint, face of emitter 0, a box); outputs (its solid angle, 0, 0, 0)
APERTURE_TEST_CONST kModeReusedLightDensity =
    4;  // item i: sample i as kModeSampleEmitter, then the ray to it: (LightHitPdf with the
        // sample's LightFaceDensity, without it, 1 if it left one, emitter hit or -1)

// Modes of reintersect_fuzz.comp (cubes and spheres from binding 2, or triangles from
// binding 3); each item writes kReintersectOutputs vec4s. info.w = 1: the negative control
// (spawn from the unmoved hit point), which must self-hit.
APERTURE_TEST_CONST kModeReintersectShape = 0;
APERTURE_TEST_CONST kModeReintersectTriangle = 1;
APERTURE_TEST_CONST kReintersectOutputs = 5;
// info.z of kModeReintersectTriangle: which hit point the spawned rays start from.
APERTURE_TEST_CONST kHitPointBarycentric = 0;  // TriangleHitPoint (lib/intersect.glsl)
APERTURE_TEST_CONST kHitPointRay = 1;          // o + t d, bounded from t: fails on slivers

struct GpuTestPush {
#ifdef __cplusplus
    glm::uvec4 info;
    glm::vec4 params[3];
#else
    uvec4 info;  // x: item count, y: mode, z: sample offset, w: material / emitter count
    // params[2].w carries the random seed as float bits (uintBitsToFloat on the host side)
    vec4 params[3];
#endif
};

#ifdef __cplusplus
static_assert(sizeof(GpuTestPush) == 64);
}  // namespace aperture::gpu
#endif
#undef APERTURE_TEST_CONST

#endif
