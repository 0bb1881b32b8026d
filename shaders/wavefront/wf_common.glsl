// Shared by the wavefront kernels: every kernel declares the same descriptor layout (the
// megakernel's scene bindings plus the path state of wf_types.h), so one binding list serves
// all pipelines. The path state is structure-of-arrays, one entry per path slot:
//   origin     vec4   ray origin, w: solid-angle pdf of the last BSDF sample (MIS)
//   direction  vec4   ray direction, w: distance to the nearest hit (written by extend)
//   throughput vec4   rgb, w: bits 0-15 random-number block, 16-23 bounce, 24 prevSpecular
//   info       uvec4  sample id, medium (kNoMedium), hit shape, hit triangle
//   bary       vec2   hit barycentrics (meshes only)
// 72 bytes, plus 4 (flag), 8 (two queues) and 4 (free list) of bookkeeping per slot.
#ifndef APERTURE_WF_COMMON_GLSL
#define APERTURE_WF_COMMON_GLSL

#extension GL_GOOGLE_include_directive : require

#include "shared/gpu_types.h"
#include "wavefront/wf_types.h"

layout(std430, binding = kBindingShapes) readonly buffer Shapes { GpuShape shapes[]; };
layout(std430, binding = kBindingMaterials) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = kBindingEmitters) readonly buffer Emitters { GpuEmitter emitters[]; };
layout(std430, binding = kBindingFilmSum) buffer FilmSum { vec4 filmSum[]; };
layout(std430, binding = kBindingFilmSumSq) buffer FilmSumSq { vec4 filmSumSq[]; };
layout(std430, binding = kBindingCounters) buffer Counters { GpuCounters counters; };
layout(std430, binding = kBindingTopNodes) readonly buffer TopNodes { GpuBvhNode topNodes[]; };
layout(std430, binding = kBindingTopShapes) readonly buffer TopShapes { uint topShapes[]; };
layout(std430, binding = kBindingMeshNodes) readonly buffer MeshNodes { GpuBvhNode meshNodes[]; };
layout(std430, binding = kBindingTriangles) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = kBindingTriangleNormals) readonly buffer TriangleNormals {
    GpuTriangleNormals triangleNormals[];
};
layout(std430, binding = kBindingEmitterCdf) readonly buffer EmitterCdf { float emitterCdf[]; };

layout(std430, binding = kWfBindingOrigin) buffer PathOrigin { vec4 pathOrigin[]; };
layout(std430, binding = kWfBindingDirection) buffer PathDirection { vec4 pathDirection[]; };
layout(std430, binding = kWfBindingThroughput) buffer PathThroughput { vec4 pathThroughput[]; };
layout(std430, binding = kWfBindingInfo) buffer PathInfo { uvec4 pathInfo[]; };
layout(std430, binding = kWfBindingBary) buffer PathBary { vec2 pathBary[]; };
layout(std430, binding = kWfBindingFlags) buffer Flags { uint flags[]; };
layout(std430, binding = kWfBindingQueues) buffer Queues { uint queues[]; };
layout(std430, binding = kWfBindingFree) buffer FreeSlots { uint freeSlots[]; };
layout(std430, binding = kWfBindingControl) coherent buffer Control { GpuWfControl control; };
layout(std430, binding = kWfBindingSamples) buffer Samples { vec4 sampleRadiance[]; };
layout(std430, binding = kWfBindingBlockSums) buffer BlockSums { uint blockSums[]; };
layout(std430, binding = kWfBindingSortKeys) buffer SortKeys { uint sortKeys[]; };
layout(std430, binding = kWfBindingSorted) buffer SortedQueue { uint sortedQueue[]; };

layout(push_constant) uniform Push { GpuPushConstants pc; };
// pc as in the megakernel; mode.z: index (0 or 1) of the queue this iteration reads.

const float kNoHit = 3.0e38;

uint PoolSize() { return control.queue.w; }
uint CurrentQueue() { return pc.mode.z; }
uint NextQueue() { return 1u - pc.mode.z; }

uint PackPathBits(uint rngBlock, uint bounce, bool prevSpecular) {
    return (rngBlock & 0xffffu) | (bounce << 16u) | (prevSpecular ? (1u << 24u) : 0u);
}
uint RngBlock(uint bits) { return bits & 0xffffu; }
uint Bounce(uint bits) { return (bits >> 16u) & 0xffu; }
bool PrevSpecular(uint bits) { return (bits & (1u << 24u)) != 0u; }

// Sample id k of a batch: pixel k mod pixels, sample index (within the batch) k / pixels, so
// the first wave covers the image once, in pixel order.
uint PixelOfSample(uint k) { return k % (pc.image.x * pc.image.y); }
uint SampleIndexOfSample(uint k) { return pc.image.z + k / (pc.image.x * pc.image.y); }

// The megakernel's random stream of (pixel, sample index, seed), resumed at `block`.
uvec4 PathRng(uint k, uint block) {
    return uvec4(PixelOfSample(k), SampleIndexOfSample(k), pc.params.x, block);
}

#endif
