// The push constants every integrator's dispatches start from: the camera (shifted by the
// scene's origin, as the shapes are), seed, depth, scene counts, integrator mode and sampler.
// Each integrator then sets only what its dispatches change (image rows, sample range, queue).
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

#include "shaders/shared/gpu_types.h"
#include "tracer/render/render_settings.h"
#include "tracer/scene/camera.h"

namespace aperture {

gpu::GpuPushConstants RenderPushConstants(const CameraBasis& camera, const RenderSettings& s,
                                          const glm::dvec3& origin, uint32_t shapeCount,
                                          uint32_t emitterCount);

}  // namespace aperture
