#include "apps/render_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "apps/render_setup.h"
#include "apps/scene_input.h"
#include "tracer/io/exr_io.h"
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
#include "tracer/util/progress.h"
#include "tracer/vk/context.h"

namespace aperture {

namespace {

std::atomic<bool> gInterrupted{false};

extern "C" void OnInterrupt(int) {
    gInterrupted.store(true);
    std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}

struct FramePlan {
    int frame = 0;
    std::vector<std::string> outputs;
    std::string stats;
};

// Output names: -o paths as given for one frame, with .N when several frames render; the
// default is the scene file's own name in the working folder (sampleScene.exr and .png, .N
// with several frames); --scene-output names them after the scene's FILE with .N, as the 2014
// base code did.
std::vector<FramePlan> PlanFrames(const Scene& scene, const RenderOptions& o) {
    const int frameCount = int(scene.camera.frames.size());
    if (o.frame && *o.frame >= frameCount) {
        throw std::runtime_error("--frame " + std::to_string(*o.frame) +
                                 " is out of range: " + scene.path + " has " +
                                 std::to_string(frameCount) + " camera frame(s)");
    }
    std::vector<FramePlan> plans;
    const bool several = !o.frame && frameCount > 1;
    for (int f = o.frame.value_or(0); f < (o.frame ? *o.frame + 1 : frameCount); ++f) {
        FramePlan p{.frame = f};
        if (o.outputs.empty() && o.sceneOutput) {
            const std::string base = InsertFrameNumber(scene.camera.file, f);
            p.outputs = {ReplaceExtension(base, ".exr"), ReplaceExtension(base, ".png")};
        } else if (o.outputs.empty()) {
            const std::string stem = std::filesystem::path(scene.path).stem().string() + ".exr";
            const std::string base = several ? InsertFrameNumber(stem, f) : stem;
            p.outputs = {base, ReplaceExtension(base, ".png")};
        } else {
            for (const std::string& out : o.outputs)
                p.outputs.push_back(several ? InsertFrameNumber(out, f) : out);
        }
        if (!o.stats.empty())
            p.stats = several ? InsertFrameNumber(o.stats, f) : o.stats;
        for (const std::string& out : p.outputs)
            FormatFromPath(out);  // throws for bad extensions
        plans.push_back(p);
    }
    return plans;
}

// The variance layer only for the independent sampler: under stratified or QMC sampling the
// per-pixel sample variance overstates the error of the mean (ExrMetadataFor says so).
void WriteOutputs(const FramePlan& plan, const FilmSums& film, const ExrMetadata& metadata,
                  bool withVariance) {
    const ImageRGB mean = FilmMean(film);
    for (const std::string& path : plan.outputs) {
        if (FormatFromPath(path) == ImageFormat::Exr) {
            const ImageRGB variance = withVariance ? FilmVarianceOfMean(film) : ImageRGB{};
            WriteExr(path, mean, withVariance ? &variance : nullptr, metadata);
        } else {
            WritePng(path, mean);
        }
        Info("wrote " + path);
    }
}

}  // namespace

int RunRender(const RenderOptions& given) {
    SetQuiet(given.quiet);
    // Everything that can fail on bad input fails here, before any file is written.
    const Scene scene = LoadSceneReporting(given.scene, given.strict, given.edition);
    std::string depthNote;
    const RenderOptions o = WithSceneDepth(given, scene, &depthNote);
    if (!depthNote.empty())
        Info(depthNote);
    const std::vector<FramePlan> plans = PlanFrames(scene, o);
    // OBJ files load once for all frames; their errors name the OBJECT that referenced them.
    const auto meshes = LoadSceneMeshes(scene, ObjLoadOptions{.strict = o.strict});
    for (const std::string& w : meshes->warnings)
        std::fprintf(stderr, "%s\n", w.c_str());
    if (!meshes->meshes.empty()) {
        char line[160];
        std::snprintf(line, sizeof line,
                      "meshes: %zu file(s), %zu triangles, load %.2f s, BVH %.2f s",
                      meshes->meshes.size(), meshes->triangles.size(), meshes->loadSeconds,
                      meshes->buildSeconds);
        Info(line);
    }
    std::vector<GpuSceneData> gpuScenes;
    for (const FramePlan& p : plans) {
        gpuScenes.push_back(BuildGpuScene(scene, p.frame, meshes, MotionBlurFor(o)));
        if (o.motionBlur && !gpuScenes.back().HasMotion()) {
            Info("frame " + std::to_string(p.frame) +
                 ": nothing moves before the next frame; no motion blur");
        }
    }
    if (o.dryRun) {
        // Everything above is what a render checks before it opens a device.
        for (const FramePlan& p : plans) {
            for (const std::string& out : p.outputs)
                std::printf("would write %s\n", out.c_str());
            if (!p.stats.empty())
                std::printf("would write %s\n", p.stats.c_str());
        }
        return 0;
    }

    // --devices: one context per entry, each driving its own MegakernelRenderer on its own thread
    // (device_scheduler.h); otherwise the one --device.
    std::vector<std::unique_ptr<vk::Context>> contexts;
    if (!o.devices.empty()) {
        contexts =
            CreateDeviceContexts(ResolveDeviceList(o.devices, vk::ListDevices()), o.validate);
    } else {
        std::string device = o.device;
        if (device.empty()) {
            if (const char* env = std::getenv("APERTURE_DEVICE"))
                device = env;
        }
        contexts.push_back(
            vk::Context::Create(vk::ContextOptions{.device = device, .validation = o.validate}));
    }
    std::vector<vk::Context*> contextList;
    std::string deviceNames;
    for (const auto& c : contexts) {
        Info("device: " + c->Info().Describe());
        contextList.push_back(c.get());
        deviceNames += (deviceNames.empty() ? "" : ", ") + c->Info().name;
    }
    const vk::Context& ctx = *contexts[0];

    gInterrupted.store(false);
    std::signal(SIGINT, OnInterrupt);
    const int width = o.width.value_or(scene.camera.width);
    const int height = o.height.value_or(scene.camera.height);
    const RendererConfig config = RendererConfigFor(o);
    double bandwidth = 0.0;  // the first device's, for --stats' rooflines (once a run)
    for (size_t i = 0; i < plans.size(); ++i) {
        const FramePlan& plan = plans[i];
        for (const std::string& w : EyeInsideObjectWarnings(scene, plan.frame)) {
            std::fprintf(stderr, "%s\n", w.c_str());
        }
        for (const std::string& w : BlackImageWarnings(scene, plan.frame))
            std::fprintf(stderr, "%s\n", w.c_str());
        const RenderSettings settings = RenderSettingsFor(o, ctx, gpuScenes[i], width, height,
                                                          o.spp.value_or(scene.camera.iterations));
        const std::unique_ptr<Renderer> integrator =
            MakeRenderer(config, contextList, gpuScenes[i]);
        if (integrator->Support().geometryPlacement) {
            const std::string notice = GeometryFallbackNotice(o, ctx, gpuScenes[i], settings);
            if (!notice.empty())
                Warning(notice);
        }
        ProgressReporter progress("frame " + std::to_string(plan.frame), settings.spp,
                                  settings.timeLimit, stderr, o.quiet);
        RenderStats stats;
        const double pixels = double(width) * double(height);
        const CameraBasis camera = ComputeCameraBasis(scene.camera, plan.frame, width, height);
        bool announced = o.quiet;  // a long render says so once, when its rate is known
        const ProgressFn onProgress = [&](int64_t spp, double seconds) {
            progress.Update(spp, seconds > 0.0 ? double(spp) * pixels / seconds : 0.0);
            if (announced || spp == 0 || seconds < 0.5)
                return;
            announced = true;
            const std::optional<double> total = progress.EstimatedTotalSeconds();
            if (total && *total > 60.0) {
                progress.Note("note: frame " + std::to_string(plan.frame) + " takes about " +
                              FormatDuration(*total) + " at this rate (" +
                              std::to_string(settings.spp) + " spp, " +
                              (o.spp ? "--spp" : "the scene's ITERATIONS") +
                              "); --spp N or --time-limit S makes it shorter");
            }
        };
        const FilmSums film =
            integrator->Render(settings, camera, onProgress, &gInterrupted, &stats);
        progress.Done(gInterrupted.load());
        const RenderReport report = integrator->Report(settings, camera, stats);
        for (const std::string& line : report.notes)
            Info(line);

        const RunInfo run =
            RunInfoFor(o, settings, report, plan.frame, deviceNames, gInterrupted.load());
        WriteOutputs(plan, film, ExrMetadataFor(run, film, stats),
                     o.sampler == gpu::kSamplerIndependent);
        if (!plan.stats.empty()) {
            if (!stats.stageBytes.empty()) {
                // The wavefront's rooflines need the device's bandwidth: measured once a run.
                if (bandwidth == 0.0)
                    bandwidth = MeasureCopyBandwidth(*contexts[0]);
                stats.bandwidth = bandwidth;
            }
            WriteStatsFile(plan.stats, run, film, stats);
            Info("wrote " + plan.stats);
        }
        if (stats.nonFiniteSamples > 0) {
            Warning(std::to_string(stats.nonFiniteSamples) +
                    " non-finite samples were dropped from the film");
        }
        if (!stats.deviceFault.empty()) {  // the film is MegakernelRenderer's last checkpoint
            std::fprintf(
                stderr,
                "aperture: error: %s\naperture: error: frame %d stopped; wrote the %lld spp "
                "accumulated before the fault\n",
                stats.deviceFault.c_str(), plan.frame, (long long)film.spp);
            return 1;
        }
        if (gInterrupted.load()) {
            Warning("interrupted: wrote frame " + std::to_string(plan.frame) + " with " +
                    std::to_string(film.spp) + " spp");
            return 130;
        }
    }
    uint32_t validationErrors = 0;
    for (const auto& c : contexts)
        validationErrors += c->ValidationErrors();
    if (o.validate && validationErrors > 0) {
        std::fprintf(stderr, "aperture: error: %u Vulkan validation error(s)\n", validationErrors);
        return 1;
    }
    return 0;
}

}  // namespace aperture
