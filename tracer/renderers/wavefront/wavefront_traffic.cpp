#include "tracer/renderers/wavefront/wavefront_traffic.h"

#include "shaders/shared/gpu_types.h"
#include "tracer/renderers/wavefront/wf_types.h"

namespace aperture {

namespace {

// Path state elements (wf_path_state.glsl): origin, direction, throughput, info, prevPoint
// are vec4 / uvec4; the sample's radiance a vec4; queue, free-list and flag entries a uint.
constexpr double kVec4 = 16, kUint = 4, kBary = 8;
// StorePath: origin, direction, throughput, prevPoint whole, info.y.
constexpr double kStorePath = 4 * kVec4 + kUint;

}  // namespace

std::array<double, 6> WavefrontStageBytes(const WavefrontTrafficConfig& c, const WavefrontWork& w) {
    const bool none = c.compaction == gpu::kCompactionNone;
    // Without compaction generate, extend and shade each read every slot's flag.
    const double slotFlags = none ? kUint * double(w.slotIterations) : 0.0;
    const double samples = double(w.samples), entries = double(w.extended);

    // generate: the free slot, the four vectors StorePath writes whole, the whole info (its
    // .y from StorePath included), the radiance, the queue entry (a flag write instead
    // without compaction).
    const double generate = samples * (kUint + 4 * kVec4 + kVec4 + kVec4 + kUint) + slotFlags;
    // extend: the queue entry, origin and direction, then direction.w and info.zw written.
    double extendPerPath = kUint + 2 * kVec4 + kUint + 2 * kUint;
    if (c.meshes)
        extendPerPath += kBary;
    if (c.motionBlur)
        extendPerPath += kUint;
    if (c.sorted)
        extendPerPath += 2 * kUint;  // info.y read, the key written
    const double extend = entries * extendPerPath + slotFlags;
    // sort: the key and the queue entry read, the sorted entry written.
    const double sort = c.sorted ? entries * 3 * kUint : 0.0;
    // shade: the queue entry, the five state vectors and the radiance read, StorePath and the
    // radiance written, then the next queue or free-list entry (appends) or the flag.
    double shadePerPath = kUint + 6 * kVec4 + kStorePath + kVec4 + kUint;
    if (c.meshes)
        shadePerPath += kBary;
    const double shade = entries * shadePerPath + slotFlags;
    // compact: scan reads every slot's flag twice and writes its queue or free-list entry;
    // none reads every slot's flag; the appending variants run inside shade.
    double compact = 0.0;
    if (c.compaction == gpu::kCompactionScan)
        compact = double(w.slotIterations) * 3 * kUint;
    else if (none)
        compact = slotFlags;
    // accumulate: each sample's radiance, each pixel's two film sums read and written.
    const double accumulate = samples * kVec4 + double(w.pixelBatches) * 4 * kVec4;
    return {generate, extend, sort, shade, compact, accumulate};
}

}  // namespace aperture
