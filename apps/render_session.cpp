#include "apps/render_session.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "apps/render_setup.h"
#include "apps/scene_input.h"
#include "tracer/io/output_paths.h"
#include "tracer/io/png_io.h"
#include "tracer/kernels/sampler_choice.h"
#include "tracer/render/film.h"
#include "tracer/render/stats_file.h"
#include "tracer/renderers/multi_device/device_scheduler.h"
#include "tracer/renderers/renderer_factory.h"
#include "tracer/renderers/wavefront/bandwidth.h"
#include "tracer/scene/emitter_checks.h"
#include "tracer/scene/parser.h"
#include "tracer/scene/scene_checks.h"
#include "tracer/util/log.h"
#include "tracer/vk/context.h"

namespace aperture {

namespace {

// --devices: one context per entry; otherwise the one --device (or APERTURE_DEVICE), as
// `aperture render` chooses.
std::vector<std::unique_ptr<vk::Context>> OpenDevices(const RenderOptions& o) {
    if (!o.devices.empty())
        return CreateDeviceContexts(ResolveDeviceList(o.devices, vk::ListDevices()), o.validate);
    std::string device = o.device;
    if (device.empty()) {
        if (const char* env = std::getenv("APERTURE_DEVICE"))
            device = env;
    }
    std::vector<std::unique_ptr<vk::Context>> contexts;
    contexts.push_back(
        vk::Context::Create(vk::ContextOptions{.device = device, .validation = o.validate}));
    return contexts;
}

// LoadSceneReporting's reporting for a scene given as text.
Scene ParseSceneTextReporting(const std::string& text, const RenderOptions& o) {
    Scene scene =
        ParseSceneText(text, o.scene, ".",
                       ParseOptions{.strict = o.strict, .edition = ParseEditionName(o.edition)});
    for (const std::string& note : scene.notes)
        Info(note);
    for (const std::string& w : scene.warnings)
        std::fprintf(stderr, "%s\n", w.c_str());
    return scene;
}

void WriteOutputs(const std::vector<std::string>& outputs, const SessionResult& r) {
    for (const std::string& path : outputs) {
        if (FormatFromPath(path) == ImageFormat::Exr)
            WriteExr(path, r.image, r.variance ? &*r.variance : nullptr, r.metadata);
        else
            WritePng(path, r.image);
        Info("wrote " + path);
    }
}

}  // namespace

SessionResult RenderSession(const RenderOptions& given, const SessionProgress& progress,
                            const std::atomic<bool>* stop, const std::string* sceneText) {
    SetQuiet(given.quiet);
    SessionResult result;
    const auto note = [&](const std::string& line) {
        Info(line);
        result.notes.push_back(line);
    };
    const Scene scene = sceneText ? ParseSceneTextReporting(*sceneText, given)
                                  : LoadSceneReporting(given.scene, given.strict, given.edition);
    std::string depthNote;
    const RenderOptions o = WithSceneDepth(given, scene, &depthNote);
    if (!depthNote.empty())
        note(depthNote);
    const int frameCount = int(scene.camera.frames.size());
    result.frame = o.frame.value_or(0);
    if (result.frame >= frameCount) {
        throw std::runtime_error("--frame " + std::to_string(result.frame) +
                                 " is out of range: " + scene.path + " has " +
                                 std::to_string(frameCount) + " camera frame(s)");
    }
    for (const std::string& out : o.outputs)
        FormatFromPath(out);  // throws for bad extensions, before any work
    const auto meshes = LoadSceneMeshes(scene, ObjLoadOptions{.strict = o.strict});
    for (const std::string& w : meshes->warnings)
        std::fprintf(stderr, "%s\n", w.c_str());
    const GpuSceneData gpuScene = BuildGpuScene(scene, result.frame, meshes, MotionBlurFor(o));
    if (o.dryRun)
        throw UsageError("--dry-run renders nothing; the module has no use for it");

    const std::vector<std::unique_ptr<vk::Context>> contexts = OpenDevices(o);
    std::vector<vk::Context*> contextList;
    std::string deviceNames;
    for (const auto& c : contexts) {
        note("device: " + c->Info().Describe());
        contextList.push_back(c.get());
        deviceNames += (deviceNames.empty() ? "" : ", ") + c->Info().name;
    }
    const vk::Context& ctx = *contexts[0];
    for (const std::string& w : EyeInsideObjectWarnings(scene, result.frame))
        std::fprintf(stderr, "%s\n", w.c_str());
    for (const std::string& w : BlackImageWarnings(scene, result.frame))
        std::fprintf(stderr, "%s\n", w.c_str());

    const int width = o.width.value_or(scene.camera.width);
    const int height = o.height.value_or(scene.camera.height);
    const RenderSettings settings =
        RenderSettingsFor(o, ctx, gpuScene, width, height, o.spp.value_or(scene.camera.iterations));
    const std::unique_ptr<Renderer> renderer =
        MakeRenderer(RendererConfigFor(o), contextList, gpuScene);
    if (renderer->Support().geometryPlacement) {
        const std::string notice = GeometryFallbackNotice(o, ctx, gpuScene, settings);
        if (!notice.empty())
            Warning(notice);
    }
    const CameraBasis camera = ComputeCameraBasis(scene.camera, result.frame, width, height);
    const int64_t total = settings.spp;
    const ProgressFn onProgress = [&](int64_t spp, double seconds) {
        if (progress)
            progress(spp, total, seconds);
    };
    RenderStats stats;
    const FilmSums film = renderer->Render(settings, camera, onProgress, stop, &stats);
    const RenderReport report = renderer->Report(settings, camera, stats);
    for (const std::string& line : report.notes)
        note(line);

    result.spp = film.spp;
    result.interrupted = stop && stop->load();
    result.deviceFault = stats.deviceFault;
    const RunInfo run =
        RunInfoFor(o, settings, report, result.frame, deviceNames, result.interrupted);
    result.image = FilmMean(film);
    // The variance layer only for the independent sampler, as the CLI's EXR (ExrMetadataFor).
    if (o.sampler == gpu::kSamplerIndependent)
        result.variance = FilmVarianceOfMean(film);
    result.metadata = ExrMetadataFor(run, film, stats);
    if (!o.stats.empty() && !stats.stageBytes.empty())
        stats.bandwidth = MeasureCopyBandwidth(*contexts[0]);  // the wavefront's rooflines
    result.statsJson = StatsJson(run, film, stats);
    WriteOutputs(o.outputs, result);
    if (!o.stats.empty()) {
        WriteStatsFile(o.stats, run, film, stats);
        Info("wrote " + o.stats);
    }
    if (stats.nonFiniteSamples > 0) {
        Warning(std::to_string(stats.nonFiniteSamples) +
                " non-finite samples were dropped from the film");
    }
    uint32_t validationErrors = 0;
    for (const auto& c : contexts)
        validationErrors += c->ValidationErrors();
    if (o.validate && validationErrors > 0)
        throw std::runtime_error(std::to_string(validationErrors) + " Vulkan validation error(s)");
    return result;
}

std::vector<std::string> DeviceDescriptions() {
    std::vector<std::string> out;
    for (const auto& d : vk::ListDevices())
        out.push_back(d.Describe());
    return out;
}

}  // namespace aperture
