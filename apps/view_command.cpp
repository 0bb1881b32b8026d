#include "apps/view_command.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "apps/render_setup.h"
#include "apps/scene_input.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/renderers/renderer_factory.h"
#include "tracer/scene/parser.h"
#include "tracer/util/log.h"
#include "tracer/viewer/viewer.h"

namespace aperture::viewer {

namespace {

std::string gGlfwError;
void OnGlfwError(int, const char* text) {
    gGlfwError = text ? text : "unknown GLFW error";
}

// The command line's side of the viewer: the options table decides what is rendered, and the W
// key asks it whether the other renderer may run with the other flags.
class OptionChoices final : public RenderChoices {
public:
    explicit OptionChoices(const RenderOptions& o) : flags_(o) {}

    MotionBlur Motion() const override { return MotionBlurFor(flags_); }
    std::unique_ptr<Renderer> MakeRenderer(vk::Context& ctx,
                                           const GpuSceneData& scene) const override {
        return aperture::MakeRenderer(RendererConfigFor(flags_), {&ctx}, scene);
    }
    RenderSettings Settings(const vk::Context& ctx, const GpuSceneData& scene, int width,
                            int height, int64_t spp) const override {
        return RenderSettingsFor(flags_, ctx, scene, width, height, spp);
    }
    std::string FallbackNotice(const vk::Context& ctx, const GpuSceneData& scene,
                               const RenderSettings& settings) const override {
        return GeometryFallbackNotice(flags_, ctx, scene, settings);
    }
    std::string SwitchRenderer() override {
        RenderOptions next = flags_;
        next.renderer = flags_.renderer == RendererKind::Wavefront ? RendererKind::Megakernel
                                                                   : RendererKind::Wavefront;
        try {
            CheckRenderOptions(next);
        } catch (const UsageError& e) {
            return e.what();
        }
        flags_ = next;
        return "";
    }
    RendererKind Kind() const override { return flags_.renderer; }
    std::string GeometryRequested() const override { return aperture::GeometryRequested(flags_); }

private:
    RenderOptions flags_;
};

// Halves a CPU device's default resolution until its longer side is at most 400 pixels:
// lavapipe on two cores traces about 0.5 M samples/s, so 800x800 would take a second per
// sample per pixel and the window would answer that slowly.
void DefaultResolution(const Scene& scene, const vk::Context& ctx, int* width, int* height) {
    *width = scene.camera.width;
    *height = scene.camera.height;
    if (ctx.Info().type != VK_PHYSICAL_DEVICE_TYPE_CPU)
        return;
    while (std::max(*width, *height) > 400 && std::min(*width, *height) >= 2) {
        *width /= 2;
        *height /= 2;
    }
}

}  // namespace

int RunView(const ViewOptions& given) {
    SetQuiet(given.render.quiet);
    const Scene scene =
        LoadSceneReporting(given.render.scene, given.render.strict, given.render.edition);
    ViewOptions o = given;
    std::string depthNote;
    o.render = WithSceneDepth(given.render, scene, &depthNote);
    if (!depthNote.empty())
        Info(depthNote);
    const int frames = int(scene.camera.frames.size());
    if (o.render.frame && *o.render.frame >= frames) {
        throw std::runtime_error("--frame " + std::to_string(*o.render.frame) +
                                 " is out of range: " + scene.path + " has " +
                                 std::to_string(frames) + " camera frame(s)");
    }

    // OBJ files load once for all frames; their errors name the OBJECT that referenced them.
    const auto meshes = LoadSceneMeshes(scene, ObjLoadOptions{.strict = o.render.strict});
    for (const std::string& w : meshes->warnings)
        std::fprintf(stderr, "%s\n", w.c_str());
    if (o.render.dryRun) {
        // What a view checks before it opens a window: flags, scene, OBJ files, --frame.
        BuildGpuScene(scene, o.render.frame.value_or(0), meshes, MotionBlurFor(o.render));
        return 0;
    }

    const GlfwApi& glfw = LoadGlfw();
    glfw.glfwSetErrorCallback(OnGlfwError);
    if (!glfw.glfwInit()) {
        std::fprintf(
            stderr,
            "aperture: error: no display to open a window on (%s); aperture view needs X11 "
            "(DISPLAY), e.g. under Xvfb: xvfb-run aperture view SCENE\n",
            gGlfwError.c_str());
        return 1;
    }
    struct GlfwSession {
        const GlfwApi& glfw;
        ~GlfwSession() { glfw.glfwTerminate(); }
    } session{glfw};
    if (!glfw.glfwVulkanSupported()) {
        std::fprintf(stderr, "aperture: error: GLFW finds no Vulkan loader for windows (%s)\n",
                     gGlfwError.c_str());
        return 1;
    }

    std::string device = o.render.device;
    if (device.empty()) {
        if (const char* env = std::getenv("APERTURE_DEVICE"))
            device = env;
    }
    auto ctx =
        vk::Context::Create(vk::ContextOptions{.device = device, .validation = o.render.validate});
    int width = 0, height = 0;
    DefaultResolution(scene, *ctx, &width, &height);
    if (o.render.width) {
        width = *o.render.width;
        height = *o.render.height;
    }
    Info("device: " + ctx->Info().Describe() + "; image " + std::to_string(width) + "x" +
         std::to_string(height));

    glfw.glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWwindow* window = glfw.glfwCreateWindow(width, height, "aperture view", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "aperture: error: cannot open a window (%s)\n", gGlfwError.c_str());
        return 1;
    }
    struct WindowGuard {
        const GlfwApi& glfw;
        GLFWwindow* window;
        ~WindowGuard() { glfw.glfwDestroyWindow(window); }
    } windowGuard{glfw, window};
    OptionChoices choices(o.render);
    RunViewer({.scenePath = o.render.scene,
               .spp = o.render.spp,
               .seed = o.render.seed,
               .frame = o.render.frame.value_or(0),
               .maxDepth = o.render.maxDepth.value_or(kDefaultMaxDepth),
               .integrator = o.render.integrator,
               .exposure = o.exposure,
               .script = o.script,
               .batchSpp = o.batchSpp,
               .savePrefix = o.savePrefix,
               .dof = o.dof},
              choices, scene, meshes, *ctx, glfw, window, width, height);
    if (o.render.validate && ctx->ValidationErrors() > 0) {
        std::fprintf(stderr, "aperture: error: %u Vulkan validation error(s)\n",
                     ctx->ValidationErrors());
        return 1;
    }
    return 0;
}

int ViewMain(const std::vector<std::string>& args) {
    if (WantsHelp(args)) {
        std::fputs(ViewUsage().c_str(), stdout);
        return 0;
    }
    ViewOptions options;
    try {
        options = ParseViewOptions(args);
    } catch (const UsageError& e) {
        return ReportUsageError("view", e);
    }
    return RunView(options);
}

}  // namespace aperture::viewer
