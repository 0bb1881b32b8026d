// The material model: what a MATERIAL block's keys mean for the shaders. REFL and REFR are the
// probabilities of a mirror bounce (tinted by SPECRGB) and of the Fresnel dielectric (REFRIOR);
// the remainder is diffuse RGB, plus a normalized Phong lobe of exponent SPECEX coloured SPECRGB
// when SPECEX > 0, the two albedos scaled down together where they sum past 1 (README
// "Materials"). The tracer uploads this; the converters translate it for POV-Ray and Mitsuba,
// so the three agree by construction. No Vulkan here.
#pragma once

#include <glm/glm.hpp>

#include "shaders/shared/gpu_types.h"
#include "tracer/scene/scene.h"

namespace aperture {

/// Rec. 709 luminance: weighs the Phong lobe against the diffuse one and emitters by power.
inline float Luminance(glm::vec3 c) {
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

/// The format's material folded into the shader's mixture model.
gpu::GpuMaterial ResolveMaterial(const Material& material);

}  // namespace aperture
