// What one render asks of an integrator: image size, the sample range and budget, the seed,
// the path depth, and the variant choices (kernel build, geometry placement, regeneration,
// compaction, sampler, light sampling). Renderer::Support (integrator.h) says which of the
// choices each one honours.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "shaders/shared/gpu_types.h"
#include "tracer/render/render_choices.h"
#include "tracer/util/named_choice.h"

namespace aperture {

/// The estimator (--integrator): gpu::kIntegrator*.
inline constexpr std::array<NamedChoice<uint32_t>, 2> kIntegratorChoices = {{
    {"path", gpu::kIntegratorPath},
    {"direct", gpu::kIntegratorDirect},
}};

struct RenderSettings {
    int width = 0;
    int height = 0;
    int64_t spp = 1;          // samples per pixel to reach (upper bound with a time limit)
    int64_t firstSample = 0;  // sample indices [firstSample, firstSample + spp): a chunk of a
                              // larger render (multi-device); the RNG stream is the index
    double timeLimit = 0.0;   // seconds; 0 = none
    uint32_t seed = 0;
    uint32_t maxDepth = 8;                       // scattering events per path
    uint32_t integrator = gpu::kIntegratorPath;  // gpu::kIntegrator*
    double targetBatchSeconds = 0.2;             // each submit stays well under a second
    // Wavefront integrator only (tracer/renderers/wavefront/: wavefront_renderer.h, wf_types.h):
    // gpu::kCompaction* (wavefront_choices.h); unset: DefaultCompaction of the device.
    std::optional<uint32_t> compaction;
    uint32_t materialSort = 0;    // gpu::kMaterialSort* (wavefront_choices.h): 0 off
    uint32_t wavefrontPaths = 0;  // path slots in flight; 0 = DefaultPathSlots of the device
    KernelChoice kernel = KernelChoice::Auto;  // how the megakernel is built (kernel_features.h)
    // Where the megakernel reads shapes and materials (geometry_placement.h); a scene that
    // does not fit runs with Storage (VariantFor().geometry, GeometryMisfit say so).
    GeometryPlacement geometry = GeometryPlacement::Storage;
    RegenerateChoice regenerate = RegenerateChoice::Auto;  // megakernel path regeneration
    // The film is copied to the host after the first batch and then at most this often, so
    // that a lost device (vk::DeviceFault) ends the render with that copy instead of nothing
    // (film_checkpoint.h; both integrators, each device of a multi-device render). 0: after
    // every batch (tests).
    double checkpointSeconds = 30.0;
    // Where the random numbers come from and how emitters are sampled (sampler_choice.h;
    // both integrators), and the samples per pixel the stratified sampler stratifies
    // (0 = firstSample + spp; a multi-device render sets its total).
    uint32_t sampler = gpu::kSamplerIndependent;
    uint32_t lightSampling = gpu::kLightSamplingArea;
    int64_t samplerSamples = 0;
    // Megakernel only (--adaptive, tracer/renderers/megakernel/adaptive_sampling.h): a pilot
    // of part of spp, then the rest spread by the pilot's per-pixel relative variance.
    bool adaptive = false;
};

}  // namespace aperture
