// The wavefront integrator (WavefrontTracer) behind the Integrator interface: what it honours and
// its maker, for the factory (tracer/integrators/integrator_factory.h).
#pragma once

#include <cstdint>
#include <memory>

#include "tracer/render/integrator.h"

namespace aperture {

IntegratorSupport WavefrontSupport();
/// materialSort: gpu::kMaterialSort* (WavefrontTracer::SetMaterialSort).
std::unique_ptr<Integrator> MakeWavefrontIntegrator(vk::Context& ctx, const GpuSceneData& scene,
                                                    uint32_t materialSort);

}  // namespace aperture
