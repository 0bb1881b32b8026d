// The one place that knows every renderer: their tables by kind and MakeRenderer. It sits above
// the renderers' folders (each knows the core in tracer/render/; the device scheduler knows only
// the Renderer interface), so the dependency arrows run one way: apps -> factory -> renderers
// -> core.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tracer/render/renderer.h"
#include "tracer/renderers/multi_device/multi_device_settings.h"

namespace aperture {

struct RendererConfig {
    RendererKind kind = RendererKind::Megakernel;
    bool scheduled = false;     // --devices: the device scheduler over `kind`, on every context
    MultiDeviceSettings multi;  // scheduled: the schedule
};

/// The table of `kind` (each renderer's own, in its .cpp).
RendererSupport SupportOf(RendererKind kind);

/// Uploads `scene` for `config.kind`: on contexts[0] (and exactly one), or, scheduled, on all
/// of them, which must outlive the renderer. What the settings ask of it is checked before
/// (SupportOf, by the options table: apps/render_options.cpp).
std::unique_ptr<Renderer> MakeRenderer(const RendererConfig& config,
                                       const std::vector<vk::Context*>& contexts,
                                       const GpuSceneData& scene);

}  // namespace aperture
