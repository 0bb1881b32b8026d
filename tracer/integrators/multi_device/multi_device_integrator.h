// The megakernel on several devices (MultiDeviceRenderer) behind the Integrator interface: what it
// honours and its maker, for the factory (tracer/integrators/integrator_factory.h).
#pragma once

#include <memory>
#include <vector>

#include "tracer/integrators/multi_device/multi_device_settings.h"
#include "tracer/render/integrator.h"

namespace aperture {

IntegratorSupport MultiDeviceSupport();
/// The contexts must outlive the integrator.
std::unique_ptr<Integrator> MakeMultiDeviceIntegrator(const std::vector<vk::Context*>& contexts,
                                                      const GpuSceneData& scene,
                                                      const MultiDeviceSettings& multi);

}  // namespace aperture
