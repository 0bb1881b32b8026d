// Specialization constant ids of every Aperture kernel, declared once for the C++ host
// (tracer/kernels/kernel_specialization.cpp builds the values) and the GLSL that declares
// the constants (`layout(constant_id = kSpec...)`), so that no id can mean two things. Both
// integrators' pipelines get the same map: a kernel ignores the ids it does not declare.
#ifndef APERTURE_SPEC_CONSTANTS_H
#define APERTURE_SPEC_CONSTANTS_H

#ifdef __cplusplus
#include <cstdint>
namespace aperture::gpu {
#define APERTURE_CONST constexpr uint32_t
#else
#define APERTURE_CONST const uint
#endif

// The scene (lib/trace.glsl): the top-level BVH is one leaf, so the shapes are looped over.
APERTURE_CONST kSpecTopIsLeaf = 0;
// The scene's features (lib/features.glsl, tracer/kernels/kernel_features.h): each defaults
// to on, the generic kernel; off, the driver removes that material's or the lens's code.
APERTURE_CONST kSpecHasMirror = 1;
APERTURE_CONST kSpecHasDielectric = 2;
APERTURE_CONST kSpecHasPhong = 3;
APERTURE_CONST kSpecHasMedium = 4;
APERTURE_CONST kSpecHasThinLens = 5;
APERTURE_CONST kSpecHasSphereEmitter = 6;
APERTURE_CONST kSpecHasCubeEmitter = 7;
// Motion blur (lib/motion.glsl).
APERTURE_CONST kSpecMotionBlur = 10;
// Where shapes and materials are read from (lib/placement.glsl): kPlacement*, and the shared
// placement's array lengths.
APERTURE_CONST kSpecGeometry = 11;
APERTURE_CONST kSpecSharedShapes = 12;
APERTURE_CONST kSpecSharedMaterials = 13;
// Megakernel only: path regeneration (tracer/renderers/megakernel/path_trace.comp).
APERTURE_CONST kSpecRegeneratePaths = 14;
// Wavefront only (tracer/renderers/wavefront/wf_types.h): the compaction variant
// (kCompaction*), the material sort (kMaterialSort*) and the phase of the scan compaction's
// kernel (0, 1, 2).
APERTURE_CONST kSpecCompaction = 15;
APERTURE_CONST kSpecMaterialSort = 16;
APERTURE_CONST kSpecScanPhase = 17;
// The estimator (lib/path_state.glsl): --sampler (kSampler*) and --light-sampling
// (kLightSampling*). Constants, not push constants: lavapipe runs both sides of a branch under
// a mask, so a run-time choice made every path pay for the Sobol and stratified code (3x).
APERTURE_CONST kSpecSampler = 18;
APERTURE_CONST kSpecLightSampling = 19;
// Where the run's counters gather before they reach the buffer (lib/sample_accumulation.glsl):
// 1 in shared memory, behind barriers (GPUs); 0 added by each invocation itself, with no
// barrier (CPU devices).
APERTURE_CONST kSpecWorkgroupCounters = 20;
// Megakernel only (--adaptive, path_trace.comp): each pixel stops at its own sample end, read
// from kBindingSampleEnd. Off, the kernel and its images are those of a render without it.
APERTURE_CONST kSpecAdaptive = 21;
// Megakernel only (lib/light_face_density.glsl): MIS at an emitter hit takes the density the
// light sample of the same vertex left (GPUs); 0 computes it again (CPU devices, where the
// recomputation runs under a mask anyway and the kept state costs more than it saves).
APERTURE_CONST kSpecReuseLightDensity = 22;
APERTURE_CONST kSpecCount = 23;

#ifdef __cplusplus
}  // namespace aperture::gpu
#endif
#undef APERTURE_CONST

#endif  // APERTURE_SPEC_CONSTANTS_H
