// The per-dispatch parameters (GpuPushConstants, shared/gpu_types.h) under the name every
// kernel reads them by.
#ifndef APERTURE_PUSH_CONSTANTS_GLSL
#define APERTURE_PUSH_CONSTANTS_GLSL

layout(push_constant) uniform Push { GpuPushConstants pc; };

#endif
