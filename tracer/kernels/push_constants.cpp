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
    pc.params = glm::uvec4(s.seed, s.maxDepth, shapeCount, emitterCount);
    const glm::uvec2 sampler = SamplerModeFor(s);  // --sampler, --light-sampling
    pc.mode = glm::uvec4(s.integrator, s.injectNanEvery, sampler.x, sampler.y);
    return pc;
}

}  // namespace aperture
