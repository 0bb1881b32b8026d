// Which parts of the megakernel a scene needs. The pipeline is built with these as
// specialization constants, so the driver compiles out the code of every feature the scene
// does not use (a scene with no glass runs no glass code), instead of branching around it.
#pragma once

#include <volk.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shaders/shared/spec_constants.h"
#include "tracer/kernels/geometry_placement.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/render/render_choices.h"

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

/// Whether `choice` turns regeneration on for a device of this type at this max depth.
bool RegeneratesPaths(RegenerateChoice choice, VkPhysicalDeviceType device, uint32_t maxDepth);

/// Whether the counters should gather in shared memory behind barriers on this device
/// (kSpecWorkgroupCounters): on GPUs; not on CPU devices, where a barrier costs lavapipe
/// 8-10% of the megakernel's time and subgroup sums need none (lib/sample_accumulation.glsl).
bool WorkgroupCountersPay(VkPhysicalDeviceType device);
/// Whether the megakernel's MIS should reuse the light sample's density of a box face
/// (kSpecReuseLightDensity): on GPUs, not on CPU devices.
bool LightDensityReusePays(VkPhysicalDeviceType device);
/// --light-sampling left out: the estimator fastest to a given error measured on each kind of
/// device (time to relMSE 1e-3 on the sample scene, docs/notes/sampling-error.md): solid-angle
/// on GPUs (NVIDIA H100: 0.85x mixed's time since box lights on the world's axes are sampled by
/// their world faces), mixed on CPU devices (lavapipe: solid-angle costs 1.6-1.8x per sample
/// for 1.54x less error).
uint32_t DefaultLightSampling(VkPhysicalDeviceType device);

/// How a baked kernel is written for the kind of device that runs it. lavapipe runs every
/// branch under a mask, taken or not, and turns a per-lane buffer read into a gather of every
/// field; a GPU skips a branch that no lane of a subgroup takes and reads records through its
/// cache (docs/notes/ceiling.md).
struct BakeChoices {
    /// The hit's records picked from the constants by selects, not read from their buffers:
    /// on CPU devices (on the H100 the loads ran 9.5% faster than the selects).
    bool recordSelects = true;
    /// Each box asked first along its thinnest axis (lib/intersect.glsl, SlabAxisMayMeet)
    /// before its slab test in shadow rays: on GPUs, where a wall that no lane's segment
    /// crosses then costs two products; on lavapipe, which runs the test anyway, it only adds
    /// them (3% slower there).
    bool slabAxisFirst = false;

    bool operator==(const BakeChoices&) const = default;
};

/// The choices that pay on this kind of device.
BakeChoices BakeChoicesFor(VkPhysicalDeviceType device);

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
    bool reuseLightDensity = false;                    // LightDensityReusePays (megakernel)
    BakeChoices bake;                                  // BakeChoicesFor the device (kind Baked)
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
