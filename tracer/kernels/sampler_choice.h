// The run-time choices of where a path's random numbers come from (--sampler) and how
// next-event estimation picks a point on an emitter (--light-sampling); the shaders'
// lib/sampler.glsl and lib/light_sampling.glsl implement them, these name and pack them.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <string>

#include "tracer/render/render_choices.h"
#include "tracer/render/render_settings.h"

namespace aperture {

/// Strata along x of the stratified sampler's 2D dimensions for n samples per pixel: the
/// largest divisor of n not above sqrt(n) (16 for 256; 1 for a prime n, strata along y only).
uint32_t StrataAlongX(uint64_t n);

/// GpuPushConstants::samplerMode (shared/gpu_types.h).
uint32_t PackSamplerMode(uint32_t sampler, uint32_t lightSampling, uint32_t strataX);

/// GpuPushConstants::samplerMode and strataSamples of a render with these settings, as both
/// renderers set them: the stratified sampler stratifies the whole render's samples per pixel
/// (samplerSamples, else firstSample + spp), of which one call may be a chunk.
glm::uvec2 SamplerModeFor(const RenderSettings& s);

}  // namespace aperture
