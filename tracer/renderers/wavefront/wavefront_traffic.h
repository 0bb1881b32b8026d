// The bytes each wavefront stage moves, as its kernels' loads and stores name them
// (wf_*.comp, wf_path_state.glsl, wf_append.glsl), so that a stage's GPU time can be set
// against the time those bytes need at the device's bandwidth: a roofline figure per stage.
// Each access of a buffer element counts its size once (a vec4 16 bytes, a write of its .w 4);
// caches, coalescing and atomics are not modelled, so a stage at its roofline is bound by
// memory and one far above it by something else (latency, divergence, launch gaps).
#pragma once

#include <array>
#include <cstdint>

namespace aperture {

struct WavefrontTrafficConfig {
    uint32_t compaction = 0;  // gpu::kCompaction*
    bool sorted = false;      // the material sort
    bool meshes = false;      // barycentrics in the path state
    bool motionBlur = false;  // extend reads the sample's shutter time
};

/// What a render's stages handled: the counts the bytes are per.
struct WavefrontWork {
    uint64_t samples = 0;         // paths generated
    uint64_t extended = 0;        // queue entries extended (and shaded)
    uint64_t slotIterations = 0;  // pool slots times iterations (kernels over every slot)
    uint64_t pixelBatches = 0;    // pixels times batches (accumulate's film sums)
};

/// Bytes per stage, in WavefrontRenderer::kStageNames order (generate, extend, sort, shade,
/// compact, accumulate).
std::array<double, 6> WavefrontStageBytes(const WavefrontTrafficConfig& config,
                                          const WavefrontWork& work);

}  // namespace aperture
