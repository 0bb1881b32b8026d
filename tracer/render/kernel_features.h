// Which parts of the megakernel a scene needs. The pipeline is built with these as
// specialization constants, so the driver compiles out the code of every feature the scene
// does not use (a scene with no glass runs no glass code), instead of branching around it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shaders/shared/spec_constants.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/render/geometry_placement.h"
#include "tracer/util/named_choice.h"

namespace aperture {

struct KernelFeatures {
    bool mirror = true;         // some material has P(mirror) > 0
    bool dielectric = true;     // some material has P(Fresnel glass) > 0
    bool phong = true;          // some remainder lobe has a Phong part
    bool medium = true;         // some dielectric encloses absorption or scattering
    bool thinLens = true;       // the camera has a lens (DOF with APERATURE > 0)
    bool sphereEmitter = true;  // some emitter is a sphere (or an ellipsoid)
    bool cubeEmitter = true;    // some emitter is a cube

    /// Every feature on: the generic pipeline, which renders any scene.
    static KernelFeatures All() { return {}; }
    /// "mirror+glass+medium", "none", ...: for logs, stats and benchmark names.
    std::string Name() const;
    bool operator==(const KernelFeatures&) const = default;
};

/// How the megakernel is built. Generic: one pipeline for every scene. Specialized: the
/// features the scene does not use compiled out. Baked: specialized, and the scene compiled
/// in as constants where an index is a constant (small scenes without meshes, see
/// baked_kernel.h): the shape loops of both traces (axis-aligned boxes as slab tests) and a
/// single emitter; the hit shape and its material, found at run time, are still read from
/// the buffers. Auto: baked when the scene allows it, else specialized.
enum class KernelChoice { Auto, Generic, Specialized, Baked };

inline constexpr std::array<NamedChoice<KernelChoice>, 4> kKernelChoices = {{
    {"auto", KernelChoice::Auto},
    {"generic", KernelChoice::Generic},
    {"specialized", KernelChoice::Specialized},
    {"baked", KernelChoice::Baked},
}};

/// The names of kKernelChoices; ParseKernelChoice throws std::invalid_argument.
const char* KernelChoiceName(KernelChoice choice);
KernelChoice ParseKernelChoice(const std::string& text);

/// Path regeneration in the megakernel (tracer/renderers/megakernel/path_trace.comp,
/// PathState): a lane whose path ends starts its pixel's next sample at once. Auto: on for GPUs
/// at max depth >= 4, where Russian roulette (from bounce 3) spreads path lengths and a subgroup
/// would idle until its longest path ends (H100, sample scene: +53% samples/s at depth 8, +74% at
/// 16, a tie at 4, but -24% at depth 2, where every path has the same few vertices); off for CPU
/// devices (lavapipe), which execute every branch under a mask and so pay the restart code in
/// every iteration (bench/NOTES.md).
enum class RegenerateChoice { Auto, On, Off };

inline constexpr std::array<NamedChoice<RegenerateChoice>, 3> kRegenerateChoices = {{
    {"auto", RegenerateChoice::Auto},
    {"on", RegenerateChoice::On},
    {"off", RegenerateChoice::Off},
}};

/// The names of kRegenerateChoices; ParseRegenerateChoice throws std::invalid_argument.
const char* RegenerateChoiceName(RegenerateChoice choice);
RegenerateChoice ParseRegenerateChoice(const std::string& text);

/// Whether `choice` turns regeneration on for a device of this type at this max depth.
bool RegeneratesPaths(RegenerateChoice choice, VkPhysicalDeviceType device, uint32_t maxDepth);

/// Whether the counters should gather in shared memory behind barriers on this device
/// (kSpecWorkgroupCounters): on GPUs; not on CPU devices, where a barrier costs lavapipe
/// 8-10% of the megakernel's time and subgroup sums need none (lib/sample_accumulation.glsl).
bool WorkgroupCountersPay(VkPhysicalDeviceType device);

/// The pipeline a render runs: how it is built and with which features.
struct KernelVariant {
    KernelChoice kind = KernelChoice::Generic;  // never Auto
    KernelFeatures features;
    /// Where shapes and materials are read: the one that runs, after any fallback to storage.
    GeometryPlacement geometry = GeometryPlacement::Storage;
    bool regeneratePaths = false;                      // RegenerateChoice resolved for the device
    uint32_t sampler = gpu::kSamplerIndependent;       // --sampler: kSampler*
    uint32_t lightSampling = gpu::kLightSamplingArea;  // --light-sampling: kLightSampling*
    bool workgroupCounters = true;                     // WorkgroupCountersPay of the device
    /// "generic", "specialized glass+medium", "baked glass+medium" (without the placement).
    std::string Name() const;
    bool operator==(const KernelVariant&) const = default;
};

/// The features of the materials the scene's shapes use; thinLens is left on (it depends on the
/// camera).
KernelFeatures FeaturesOf(const GpuSceneData& scene);

// Values of the specialization constants, indexed by id (shaders/shared/spec_constants.h).
using SpecializationValues = std::array<uint32_t, gpu::kSpecCount>;

/// Writes the feature flags into their slots of `values` (the others are left as they are).
void SetFeatureConstants(const KernelFeatures& features, SpecializationValues& values);

}  // namespace aperture
