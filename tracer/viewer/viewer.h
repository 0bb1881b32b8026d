// The interactive viewer's loop: a window that shows the image converging (the film accumulated
// batch by batch), the orbit camera, keys and scripted input, saving and capturing. What is
// rendered, and whether the other renderer may run, is the caller's to decide (RenderChoices:
// `aperture view` answers with its options table, apps/view_command.cpp), so the loop knows no
// command line.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "tracer/model/gpu_scene.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/renderer.h"
#include "tracer/scene/scene.h"
#include "tracer/viewer/glfw_library.h"
#include "tracer/vk/context.h"

namespace aperture::viewer {

/// What the viewer renders with, as the command line chose it.
class RenderChoices {
public:
    virtual ~RenderChoices() = default;
    virtual MotionBlur Motion() const = 0;
    virtual std::unique_ptr<Renderer> MakeRenderer(vk::Context& ctx,
                                                   const GpuSceneData& scene) const = 0;
    /// A batch's settings: `spp` samples at width x height, every variant choice the flags made.
    virtual RenderSettings Settings(const vk::Context& ctx, const GpuSceneData& scene, int width,
                                    int height, int64_t spp) const = 0;
    /// The notice for a geometry placement the scene does not fit; empty when it fits.
    virtual std::string FallbackNotice(const vk::Context& ctx, const GpuSceneData& scene,
                                       const RenderSettings& settings) const = 0;
    /// The W key: switch to the other renderer if the other choices allow it; else the reason
    /// (nothing changes then).
    virtual std::string SwitchRenderer() = 0;
    virtual RendererKind Kind() const = 0;
    /// "auto", or the placement asked for (for the saved EXR's header).
    virtual std::string GeometryRequested() const = 0;
};

struct ViewerSettings {
    std::string scenePath;
    std::optional<int64_t> spp;  // stop accumulating there; unset: never
    uint32_t seed = 0;           // the first batch's; batch k uses seed + k
    int frame = 0;               // the camera frame to start at
    uint32_t maxDepth = 8;
    uint32_t integrator = 0;  // gpu::kIntegrator* at the start (the I key toggles it)
    float exposure = 0.0f;    // display only
    std::string script;       // scripted input (script.h)
    int64_t batchSpp = 0;     // samples per batch; 0 = adapted to about 0.1 s
    std::string savePrefix;   // the S key's files; empty = the scene's FILE, plus .view
    bool dof = true;          // start with the keyframe's lens
};

/// Runs the window until Q, Esc, a script's quit or the window closes.
void RunViewer(const ViewerSettings& settings, RenderChoices& choices, const Scene& scene,
               std::shared_ptr<const MeshGeometry> meshes, vk::Context& ctx, const GlfwApi& glfw,
               GLFWwindow* window, int width, int height);

}  // namespace aperture::viewer
