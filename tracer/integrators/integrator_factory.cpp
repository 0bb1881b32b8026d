#include "tracer/integrators/integrator_factory.h"

#include <stdexcept>

#include "tracer/integrators/megakernel/megakernel_integrator.h"
#include "tracer/integrators/multi_device/multi_device_integrator.h"
#include "tracer/integrators/wavefront/wavefront_integrator.h"

namespace aperture {

IntegratorSupport SupportOf(IntegratorKind kind) {
    switch (kind) {
        case IntegratorKind::Megakernel:
            return MegakernelSupport();
        case IntegratorKind::Wavefront:
            return WavefrontSupport();
        case IntegratorKind::MultiDevice:
            return MultiDeviceSupport();
    }
    throw std::invalid_argument("unknown integrator kind");
}

std::unique_ptr<Integrator> MakeIntegrator(const IntegratorConfig& config,
                                           const std::vector<vk::Context*>& contexts,
                                           const GpuSceneData& scene) {
    if (contexts.empty())
        throw std::invalid_argument("MakeIntegrator: no device");
    if (config.kind != IntegratorKind::MultiDevice && contexts.size() != 1) {
        throw std::invalid_argument(std::string("the ") + IntegratorKindName(config.kind) +
                                    " integrator renders on one device");
    }
    switch (config.kind) {
        case IntegratorKind::Megakernel:
            return MakeMegakernelIntegrator(*contexts[0], scene);
        case IntegratorKind::Wavefront:
            return MakeWavefrontIntegrator(*contexts[0], scene, config.materialSort);
        case IntegratorKind::MultiDevice:
            return MakeMultiDeviceIntegrator(contexts, scene, config.multi);
    }
    throw std::invalid_argument("unknown integrator kind");
}

}  // namespace aperture
