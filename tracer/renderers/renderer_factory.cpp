#include "tracer/renderers/renderer_factory.h"

#include <stdexcept>

#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/renderers/multi_device/device_scheduler.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"

namespace aperture {

RendererSupport SupportOf(RendererKind kind) {
    switch (kind) {
        case RendererKind::Megakernel:
            return MegakernelSupport();
        case RendererKind::Wavefront:
            return WavefrontSupport();
    }
    throw std::invalid_argument("unknown renderer kind");
}

std::unique_ptr<Renderer> MakeRenderer(const RendererConfig& config,
                                       const std::vector<vk::Context*>& contexts,
                                       const GpuSceneData& scene) {
    if (contexts.empty())
        throw std::invalid_argument("MakeRenderer: no device");
    const RendererMaker make =
        [kind = config.kind](vk::Context& ctx, const GpuSceneData& s) -> std::unique_ptr<Renderer> {
        if (kind == RendererKind::Wavefront)
            return std::make_unique<WavefrontRenderer>(ctx, s);
        return std::make_unique<MegakernelRenderer>(ctx, s);
    };
    if (config.scheduled)
        return std::make_unique<DeviceScheduler>(contexts, scene, make, config.multi);
    if (contexts.size() != 1) {
        throw std::invalid_argument(std::string("the ") + RendererKindName(config.kind) +
                                    " renderer renders on one device; schedule several");
    }
    return make(*contexts[0], scene);
}

}  // namespace aperture
