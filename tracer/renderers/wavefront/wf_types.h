// Wavefront integrator: descriptor bindings after the scene's (shared/gpu_types.h), the
// control block the kernels keep their queue counts in, and the compaction variants. Shared
// by the C++ host (wavefront_renderer.cpp) and the GLSL kernels of this folder.
// Include shared/gpu_types.h first.
#ifndef APERTURE_WF_TYPES_H
#define APERTURE_WF_TYPES_H

#ifdef __cplusplus
namespace aperture::gpu {
#define APERTURE_CONST constexpr uint32_t
#else
#define APERTURE_CONST const uint
#endif

// Bindings 0..15 are the megakernel's (scene, film sums, counters, motion, the uniform
// placement's blocks: shared/gpu_types.h); the wavefront's storage buffers follow.
// Path state, structure of arrays, one entry per path slot (wf_path_state.glsl):
APERTURE_CONST kWfBindingFirst = kBindingCount + kUniformBindingCount;
APERTURE_CONST kWfBindingOrigin =
    kWfBindingFirst + 0;  // vec4: ray origin xyz, w: pdf of the last BSDF sample
APERTURE_CONST kWfBindingDirection =
    kWfBindingFirst + 1;  // vec4: ray direction xyz, w: nearest hit t (extend)
APERTURE_CONST kWfBindingThroughput =
    kWfBindingFirst + 2;  // vec4: rgb, w: packed bits (wf_path_state.glsl)
APERTURE_CONST kWfBindingInfo =
    kWfBindingFirst + 3;  // uvec4: sample id, medium, hit shape, hit triangle
APERTURE_CONST kWfBindingBary = kWfBindingFirst + 4;  // vec2: hit barycentrics (meshes)
APERTURE_CONST kWfBindingPrevPoint =
    kWfBindingFirst + 5;  // vec4: xyz: the last BSDF sample's vertex
                          // (MIS), w: the sample's shutter time
// Queues and bookkeeping:
APERTURE_CONST kWfBindingFlags =
    kWfBindingFirst + 6;  // uint per slot: 1 = path alive after shade (none, scan)
APERTURE_CONST kWfBindingQueues =
    kWfBindingFirst + 7;  // uint[2 * pool]: two queues of slot indices, ping-pong
APERTURE_CONST kWfBindingFree =
    kWfBindingFirst + 8;  // uint[pool]: free slots (dead paths) for regeneration
APERTURE_CONST kWfBindingControl = kWfBindingFirst + 9;  // GpuWfControl
APERTURE_CONST kWfBindingSamples =
    kWfBindingFirst + 10;  // vec4 per sample of the batch: rgb radiance, a: bits
                           // of the number of surfaces hit
APERTURE_CONST kWfBindingBlockSums = kWfBindingFirst + 11;  // uint per scan block (scan compaction)
// Material sort (kMaterialSortBin): extend writes each queue entry's bin, the sort kernel
// scatters the queue's slots into the sorted queue, grouped by bin; shade and compaction read
// the sorted queue instead of the current one.
APERTURE_CONST kWfBindingSortKeys =
    kWfBindingFirst + 12;  // uint per queue position: bin of its hit (kWfBin*)
APERTURE_CONST kWfBindingSorted =
    kWfBindingFirst + 13;  // uint[pool]: the current queue's slots, by bin
APERTURE_CONST kWfBindingCount = kWfBindingFirst + 14;

// GpuPushConstants::samplerMode bit that names the queue (0 or 1) an iteration reads; the
// sampler's bits (shared/gpu_types.h) share the word.
APERTURE_CONST kWfQueueBit = 1u << 8;

APERTURE_CONST kWfGroupSize = 64;           // threads per workgroup of the 1D kernels
APERTURE_CONST kWfScanGroupSize = 256;      // elements per block of the scan compaction
APERTURE_CONST kWfTrackedIterations = 256;  // iterations whose queue length is recorded
// Counters the kernels add their rays to, each subgroup to the one its workgroup index picks:
// one counter for all would queue every subgroup's atomic on one address (tens of thousands
// per iteration on a large GPU). The host adds them up after each batch.
APERTURE_CONST kWfRayCounters = 32;

// Compaction variants (RenderSettings::compaction; specialization constant kSpecCompaction).
// Atomic and subgroup append inside shade, which knows whether its path goes on: no kernel
// of their own, no flags written and read back, but the queue comes out in arrival order.
// Scan needs every slot's flag first, so it runs after shade in three kernels of its own, and
// leaves the queue in slot order (wf_compact_scan.comp says why that pays).
APERTURE_CONST kCompactionNone = 0;      // one thread per slot every stage; dead lanes idle
APERTURE_CONST kCompactionAtomic = 1;    // shade: one atomicAdd per surviving / dead path
APERTURE_CONST kCompactionSubgroup = 2;  // shade: ballot + one atomicAdd per subgroup
APERTURE_CONST kCompactionScan = 3;      // prefix sum of the slots' flags, then scatter
APERTURE_CONST kCompactionCount = 4;

// Material sort before shade (RenderSettings::materialSort; kSpecMaterialSort); needs a
// queue, so not with kCompactionNone.
APERTURE_CONST kMaterialSortOff = 0;  // shade reads the queue in the order compaction left
APERTURE_CONST kMaterialSortBin = 1;  // counting sort of the queue by material class
APERTURE_CONST kMaterialSortCount = 2;

// Bins of the material sort: the branch of shade's code the path takes at its hit, decided
// from the hit and the material's lobe probabilities (wf_sort.glsl, MaterialBin). Material
// classes rather than material ids: the code path is what diverges in a subgroup (two
// diffuse materials of different colours run the same instructions), and a fixed, small
// number of bins keeps the scan trivial for any size of material table.
APERTURE_CONST kWfBinMiss = 0;     // no hit outside a medium: the path ends at once
APERTURE_CONST kWfBinEmitter = 1;  // emission with MIS, then the path ends
APERTURE_CONST kWfBinMedium = 2;   // inside a medium: free-flight sampling first
APERTURE_CONST kWfBinDiffuse = 3;  // remainder lobe only, Lambertian: NEE + cosine sampling
APERTURE_CONST kWfBinPhong = 4;    // remainder lobe only, with a Phong lobe
APERTURE_CONST kWfBinMirror = 5;   // REFL = 1
APERTURE_CONST kWfBinGlass = 6;    // REFR = 1 (dielectric only)
APERTURE_CONST kWfBinMixed = 7;    // several lobes: each path picks one at random
APERTURE_CONST kWfSortBins = 8;

// Queue counts and indirect dispatch arguments, all on the GPU; the host reads the block
// only between submits, to see whether the batch is done.
struct GpuWfControl {
    uvec4 generateArgs;  // xyz: VkDispatchIndirectCommand of the generate kernel, w: unused
    uvec4 pathArgs;      // xyz: extend / shade / compact over the current queue, w: unused
    uvec4 scanArgs;      // xyz: scan blocks over the current queue, w: unused
    uvec4 queue;         // x, y: lengths of queues 0 and 1, z: free slots, w: pool size
    uvec4 samples;       // x: next sample id, y: samples in the batch, z: first sample id
                         // generated this iteration, w: its queue position
    uvec4 iteration;     // x: iterations run, y: generated this iteration, zw: unused
    // Material sort: paths per bin this iteration (extend), paths scattered per bin so far
    // (sort kernel), and the batch's paths per bin before this iteration (setup adds the
    // counts and clears both; the batch's total is sortTotal + sortCount at its end).
    uint sortCount[kWfSortBins];
    uint sortCursor[kWfSortBins];
    uint sortTotal[kWfSortBins];
    uint alive[kWfTrackedIterations];  // paths extended in iteration i (the first ones)
    uint rays[kWfRayCounters];         // rays traced this batch (kWfRayCounters)
};

#ifdef __cplusplus
static_assert(sizeof(GpuWfControl) ==
              96 + 3 * 4 * kWfSortBins + 4 * kWfTrackedIterations + 4 * kWfRayCounters);
}  // namespace aperture::gpu
#undef APERTURE_CONST
#else
#undef APERTURE_CONST
#endif

#endif  // APERTURE_WF_TYPES_H
