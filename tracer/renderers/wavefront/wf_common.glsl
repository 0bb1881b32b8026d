// Shared by the wavefront kernels: the queues and bookkeeping of wf_types.h, the path state's
// buffers (wf_path_state.glsl reads and writes them), the film and counters, the push
// constants, and the wavefront's specialization constants. Every kernel has the same
// descriptor layout (the megakernel's bindings, then these), so one binding list serves all
// pipelines; the kernels that trace or shade include lib/scene.glsl for the scene's buffers.
#ifndef APERTURE_WF_COMMON_GLSL
#define APERTURE_WF_COMMON_GLSL

#extension GL_GOOGLE_include_directive : require

#include "shared/gpu_types.h"
#include "shared/spec_constants.h"
#include "wf_types.h"
#include "lib/film_bindings.glsl"
#include "lib/push_constants.glsl"
// pc as in the megakernel; samplerMode bit 8 (kWfQueueBit): the queue this iteration reads.

layout(std430, binding = kWfBindingOrigin) buffer PathOrigin { vec4 pathOrigin[]; };
layout(std430, binding = kWfBindingDirection) buffer PathDirection { vec4 pathDirection[]; };
layout(std430, binding = kWfBindingThroughput) buffer PathThroughput { vec4 pathThroughput[]; };
layout(std430, binding = kWfBindingInfo) buffer PathInfo { uvec4 pathInfo[]; };
layout(std430, binding = kWfBindingBary) buffer PathBary { vec2 pathBary[]; };
layout(std430, binding = kWfBindingPrevPoint) buffer PathPrevPoint { vec4 pathPrevPoint[]; };
layout(std430, binding = kWfBindingFlags) buffer Flags { uint flags[]; };
layout(std430, binding = kWfBindingQueues) buffer Queues { uint queues[]; };
layout(std430, binding = kWfBindingFree) buffer FreeSlots { uint freeSlots[]; };
layout(std430, binding = kWfBindingControl) coherent buffer Control { GpuWfControl control; };
layout(std430, binding = kWfBindingSamples) buffer Samples { vec4 sampleRadiance[]; };
layout(std430, binding = kWfBindingBlockSums) buffer BlockSums { uint blockSums[]; };
layout(std430, binding = kWfBindingSortKeys) buffer SortKeys { uint sortKeys[]; };
layout(std430, binding = kWfBindingSorted) buffer SortedQueue { uint sortedQueue[]; };

// kCompaction*: how the queue of live paths is rebuilt after shade. Without compaction there
// is no queue: every kernel runs over all slots. The host always sets it (the default belongs
// to DefaultCompaction, wavefront_renderer.cpp), so the value here is only GLSL's syntax.
layout(constant_id = kSpecCompaction) const uint kCompaction = kCompactionNone;
const bool kNoCompaction = kCompaction == kCompactionNone;
// kMaterialSort*: with the sort, shade reads sortedQueue (wf_sort.comp).
layout(constant_id = kSpecMaterialSort) const uint kMaterialSort = kMaterialSortOff;

uint PoolSize() { return control.queue.w; }
uint CurrentQueue() { return (pc.samplerMode & kWfQueueBit) != 0u ? 1u : 0u; }
uint NextQueue() { return 1u - CurrentQueue(); }

// The path slot that dispatch index i of extend or shade works on: without compaction slot
// i, if its path is alive; with it, entry i of the current queue, or of the sorted queue
// once the material sort has run (`sorted`). False when i has no path this iteration.
bool SlotInFlight(uint i, bool sorted, out uint slot) {
    slot = i;
    if (kNoCompaction) return i < PoolSize() && flags[i] != 0u;
    if (i >= control.queue[CurrentQueue()]) return false;
    slot = sorted ? sortedQueue[i] : queues[CurrentQueue() * PoolSize() + i];
    return true;
}

// Adds n rays to the batch's count: call from one lane of a subgroup.
void CountRays(uint n) {
    if (n > 0u) atomicAdd(control.rays[gl_WorkGroupID.x % kWfRayCounters], n);
}

// Sample id k of a batch: pixel k mod pixels, sample index (within the batch) k / pixels, so
// the first wave covers the image once, in pixel order.
uint PixelOfSample(uint k) { return k % (pc.width * pc.height); }
uint SampleIndexOfSample(uint k) { return pc.firstSample + k / (pc.width * pc.height); }

// The megakernel's random stream of (pixel, sample index, seed), resumed at `block`.
uvec4 PathRng(uint k, uint block) {
    return uvec4(PixelOfSample(k), SampleIndexOfSample(k), pc.seed, block);
}

#endif
