// The one place that knows all three integrators: their tables by kind and MakeIntegrator.
// It sits above the integrators' folders (each knows the core in tracer/render/, the
// multi-device one also the megakernel it runs on every device), so the dependency arrows run
// one way: apps -> factory -> integrators -> core.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tracer/integrators/multi_device/multi_device_settings.h"
#include "tracer/render/integrator.h"

namespace aperture {

struct IntegratorConfig {
    IntegratorKind kind = IntegratorKind::Megakernel;
    uint32_t materialSort = 0;  // wavefront: gpu::kMaterialSort* (WavefrontTracer::SetMaterialSort)
    MultiDeviceSettings multi;  // multi-device: the schedule
};

/// The table of `kind` (each integrator's own, in its *_integrator.cpp).
IntegratorSupport SupportOf(IntegratorKind kind);

/// Uploads `scene` for `config.kind`: Megakernel and Wavefront use contexts[0] (and want exactly
/// one), MultiDevice all of them, which must outlive the integrator. What the settings ask of
/// it is checked before (SupportOf by the options table, apps/render_options.cpp).
std::unique_ptr<Integrator> MakeIntegrator(const IntegratorConfig& config,
                                           const std::vector<vk::Context*>& contexts,
                                           const GpuSceneData& scene);

}  // namespace aperture
