#include "tracer/kernels/push_constants.h"

#include "tracer/kernels/sampler_choice.h"
#include "tracer/model/gpu_scene.h"

namespace aperture {

gpu::GpuPushConstants RenderPushConstants(const CameraBasis& camera, const RenderSettings& s,
                                          const glm::dvec3& origin, uint32_t shapeCount,
                                          uint32_t emitterCount) {
    gpu::GpuPushConstants pc{};
    FillCamera(camera, s.width, s.height, pc);
    pc.eye = glm::vec4(glm::vec3(glm::dvec3(camera.eye) - origin), pc.eye.w);
    pc.seed = s.seed;
    pc.maxDepth = s.maxDepth;
    pc.shapeCount = shapeCount;
    pc.emitterCount = emitterCount;
    const glm::uvec2 sampler = SamplerModeFor(s);  // --sampler, --light-sampling
    pc.integrator = s.integrator;
    pc.samplerMode = sampler.x;
    pc.strataSamples = sampler.y;
    return pc;
}

}  // namespace aperture
