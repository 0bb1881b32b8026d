// The scene's features as specialization constants (tracer/kernels/kernel_features.h). Each
// defaults to on, the generic kernel; off, the driver removes that material's or the lens's
// code from the pipeline. lib/bsdf.glsl includes it (its Phong lobe follows kHasPhong).
#ifndef APERTURE_FEATURES_GLSL
#define APERTURE_FEATURES_GLSL

#include "shared/spec_constants.h"

layout(constant_id = kSpecHasMirror) const bool kHasMirror = true;
layout(constant_id = kSpecHasDielectric) const bool kHasDielectric = true;
layout(constant_id = kSpecHasPhong) const bool kHasPhong = true;
layout(constant_id = kSpecHasMedium) const bool kHasMedium = true;
layout(constant_id = kSpecHasThinLens) const bool kHasThinLens = true;
// Which analytic shapes emit: with one kind only, the other's light-sampling branches fold away
// (lavapipe would run them under a mask for every sample). Mesh emitters follow APERTURE_MESHES.
layout(constant_id = kSpecHasSphereEmitter) const bool kHasSphereEmitter = true;
layout(constant_id = kSpecHasCubeEmitter) const bool kHasCubeEmitter = true;
#define APERTURE_HAS_PHONG kHasPhong

#endif
