// From the flags to what an integrator takes, the same for `aperture render` and `aperture
// view`: the RenderSettings of a frame and the RendererConfig that MakeRenderer builds.
#pragma once

#include <cstdint>
#include <string>

#include "apps/options.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/render/stats_file.h"
#include "tracer/renderers/renderer_factory.h"
#include "tracer/scene/scene.h"
#include "tracer/vk/context.h"

namespace aperture {

/// "auto", or the placement --geometry asked for.
std::string GeometryRequested(const RenderOptions& o);

}  // namespace aperture

namespace aperture {

/// --renderer, --devices, --material-sort, --deterministic and --chunk-spp.
RendererConfig RendererConfigFor(const RenderOptions& o);

/// The options with the scene's DEPTH (2015 on) as the max depth where --max-depth was not
/// given, as its ITERATIONS is the default spp; *note says so (empty when nothing changed).
RenderOptions WithSceneDepth(RenderOptions o, const Scene& scene, std::string* note);

/// --motion-blur.
MotionBlur MotionBlurFor(const RenderOptions& o);

/// A frame's settings: `spp` samples at width x height, --time-limit, --seed, --max-depth,
/// --integrator, and the variant flags of the integrator the flags select (--geometry auto
/// resolved for this device and scene where the integrator places geometry at all).
RenderSettings RenderSettingsFor(const RenderOptions& o, const vk::Context& ctx,
                                 const GpuSceneData& scene, int width, int height, int64_t spp);

/// What a frame's render ran, for its EXR header and stats file: the options, the settings
/// of the frame and the renderer's report.
RunInfo RunInfoFor(const RenderOptions& o, const RenderSettings& settings,
                   const RenderReport& report, int frame, const std::string& device,
                   bool interrupted);

/// The notice for an explicit --geometry the scene does not fit on this device (it then reads
/// storage buffers, as MegakernelRenderer::VariantFor does); empty when it fits or was not asked
/// for.
std::string GeometryFallbackNotice(const RenderOptions& o, const vk::Context& ctx,
                                   const GpuSceneData& scene, const RenderSettings& settings);

}  // namespace aperture
