// The megakernel (PathTracer) behind the Integrator interface: what it honours and its maker, for
// the factory (tracer/integrators/integrator_factory.h).
#pragma once

#include <memory>

#include "tracer/render/integrator.h"

namespace aperture {

IntegratorSupport MegakernelSupport();
std::unique_ptr<Integrator> MakeMegakernelIntegrator(vk::Context& ctx, const GpuSceneData& scene);

}  // namespace aperture
