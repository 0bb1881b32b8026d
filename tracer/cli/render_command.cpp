#include "tracer/cli/render_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "tracer/cli/stats_file.h"
#include "tracer/io/exr_io.h"
#include "tracer/io/output_paths.h"
#include "tracer/io/png_io.h"
#include "tracer/render/film.h"
#include "tracer/render/multi_device_render.h"
#include "tracer/render/path_tracer.h"
#include "tracer/render/sampler_choice.h"
#include "tracer/render/wavefront_tracer.h"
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
// default is the scene's FILE with .N (as the 2014 base code named them) as .exr and .png.
std::vector<FramePlan> PlanFrames(const Scene& scene, const RenderOptions& o) {
    const int frameCount = int(scene.camera.frames.size());
    if (o.frame && *o.frame >= frameCount) {
        throw std::runtime_error("--frame " + std::to_string(*o.frame) + " is out of range: " +
                                 scene.path + " has " + std::to_string(frameCount) + " camera frame(s)");
    }
    std::vector<FramePlan> plans;
    const bool several = !o.frame && frameCount > 1;
    for (int f = o.frame.value_or(0); f < (o.frame ? *o.frame + 1 : frameCount); ++f) {
        FramePlan p{.frame = f};
        if (o.outputs.empty()) {
            const std::string base = InsertFrameNumber(scene.camera.file, f);
            p.outputs = {ReplaceExtension(base, ".exr"), ReplaceExtension(base, ".png")};
        } else {
            for (const std::string& out : o.outputs) p.outputs.push_back(several ? InsertFrameNumber(out, f) : out);
        }
        if (!o.stats.empty()) p.stats = several ? InsertFrameNumber(o.stats, f) : o.stats;
        for (const std::string& out : p.outputs) FormatFromPath(out);  // throws for bad extensions
        plans.push_back(p);
    }
    return plans;
}

// The variance layer only for the independent sampler: under stratified or QMC sampling the
// per-pixel sample variance overstates the error of the mean (ExrMetadataFor says so).
void WriteOutputs(const FramePlan& plan, const FilmSums& film, const ExrMetadata& metadata, bool withVariance) {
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

int RunRender(const RenderOptions& o) {
    SetQuiet(o.quiet);
    // Everything that can fail on bad input fails here, before any file is written.
    const Scene scene = LoadScene(o.scene, ParseOptions{.strict = o.strict});
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    const std::vector<FramePlan> plans = PlanFrames(scene, o);
    // OBJ files load once for all frames; their errors name the OBJECT that referenced them.
    const auto meshes = LoadSceneMeshes(scene, ObjLoadOptions{.strict = o.strict});
    for (const std::string& w : meshes->warnings) std::fprintf(stderr, "%s\n", w.c_str());
    if (!meshes->meshes.empty()) {
        char line[160];
        std::snprintf(line, sizeof line, "meshes: %zu file(s), %zu triangles, load %.2f s, BVH %.2f s",
                      meshes->meshes.size(), meshes->triangles.size(), meshes->loadSeconds,
                      meshes->buildSeconds);
        Info(line);
    }
    std::vector<GpuSceneData> gpuScenes;
    const MotionBlur motion = o.motionBlur ? MotionBlur::On : MotionBlur::Off;
    for (const FramePlan& p : plans) {
        gpuScenes.push_back(BuildGpuScene(scene, p.frame, meshes, motion));
        if (o.motionBlur && !gpuScenes.back().HasMotion()) {
            Info("frame " + std::to_string(p.frame) + ": nothing moves before the next frame; no motion blur");
        }
    }

    // --devices: one context per entry, each driving its own PathTracer on its own thread
    // (multi_device_render.h); otherwise the one --device.
    std::vector<std::unique_ptr<vk::Context>> contexts;
    if (!o.devices.empty()) {
        contexts = CreateDeviceContexts(ResolveDeviceList(o.devices, vk::ListDevices()), o.validate);
    } else {
        std::string device = o.device;
        if (device.empty()) {
            if (const char* env = std::getenv("APERTURE_DEVICE")) device = env;
        }
        contexts.push_back(vk::Context::Create(vk::ContextOptions{.device = device, .validation = o.validate}));
    }
    std::vector<vk::Context*> contextList;
    std::string deviceNames;
    for (const auto& c : contexts) {
        Info("device: " + c->Info().Describe());
        contextList.push_back(c.get());
        deviceNames += (deviceNames.empty() ? "" : ", ") + c->Info().name;
    }
    vk::Context* ctx = contexts[0].get();

    gInterrupted.store(false);
    std::signal(SIGINT, OnInterrupt);
    const int width = o.width.value_or(scene.camera.width);
    const int height = o.height.value_or(scene.camera.height);
    for (size_t i = 0; i < plans.size(); ++i) {
        const FramePlan& plan = plans[i];
        for (const std::string& w : EyeInsideObjectWarnings(scene, plan.frame)) {
            std::fprintf(stderr, "%s\n", w.c_str());
        }
        RenderSettings settings{
            .width = width,
            .height = height,
            .spp = o.spp.value_or(scene.camera.iterations),
            .timeLimit = o.timeLimit,
            .seed = o.seed,
            .maxDepth = o.maxDepth,
            .integrator = o.integrator == "direct" ? gpu::kIntegratorDirect : gpu::kIntegratorPath,
            .kernel = ParseKernelChoice(o.kernel),
            .geometry = o.geometry == "auto"
                            ? AutoPlacement(ctx->Info().type, gpuScenes[i].shapes.size(),
                                            gpuScenes[i].materials.size(), ctx->Limits())
                            : ParseGeometryPlacement(o.geometry),
            .regenerate = ParseRegenerateChoice(o.regenerate),
            .sampler = ParseSampler(o.sampler),
            .lightSampling = ParseLightSampling(o.lightSampling),
        };
        settings.samplerSamples = settings.spp;  // the strata span the whole render, all devices
        std::unique_ptr<PathTracer> tracer;
        std::unique_ptr<MultiDeviceRenderer> multi;
        // --integrator-impl wavefront: the kernel-per-stage integrator, one device.
        std::unique_ptr<WavefrontTracer> wavefront;
        if (o.integratorImpl == "wavefront") {
            if (!o.devices.empty()) throw std::runtime_error("--integrator-impl wavefront renders on one device");
            ParseCompaction(o.compaction, &settings.compaction);
            wavefront = std::make_unique<WavefrontTracer>(*ctx, gpuScenes[i]);
            uint32_t sort = 0;
            ParseMaterialSort(o.materialSort, &sort);
            wavefront->SetMaterialSort(sort);
        } else if (o.devices.empty()) {
            tracer = std::make_unique<PathTracer>(*ctx, gpuScenes[i]);
        } else {
            multi = std::make_unique<MultiDeviceRenderer>(contextList, gpuScenes[i]);
        }
        if (!wavefront && o.geometry != "auto") {
            // The same test PathTracer::VariantFor makes (on the first device, with --devices).
            const std::string misfit = PlacementMisfit(settings.geometry, gpuScenes[i].shapes.size(),
                                                       gpuScenes[i].materials.size(), ctx->Limits());
            if (!misfit.empty()) {
                Warning("--geometry " + o.geometry + ": " + misfit +
                        "; reading shapes and materials from storage buffers instead");
            }
        }
        ProgressReporter progress("frame " + std::to_string(plan.frame), settings.spp,
                                  settings.timeLimit, stderr, o.quiet);
        RenderStats stats;
        const double pixels = double(width) * double(height);
        const CameraBasis camera = ComputeCameraBasis(scene.camera, plan.frame, width, height);
        const ProgressFn onProgress = [&](int64_t spp, double seconds) {
            progress.Update(spp, seconds > 0.0 ? double(spp) * pixels / seconds : 0.0);
        };
        MultiDeviceResult shared;
        if (multi) {
            shared = multi->Render(settings, {.deterministic = o.deterministic, .chunkSpp = o.chunkSpp},
                                   camera, onProgress, &gInterrupted);
            stats = shared.stats;
        }
        const FilmSums film = multi       ? std::move(shared.film)
                              : wavefront ? wavefront->Render(settings, camera, onProgress, &gInterrupted, &stats)
                                          : tracer->Render(settings, camera, onProgress, &gInterrupted, &stats);
        progress.Done();
        if (wavefront) Info(DescribeWavefrontStats(settings, stats));
        if (wavefront && o.materialSort != "off") {
            Info(DescribeBinTotals(wavefront->BinTotals()));
        }
        for (const DeviceShare& d : shared.devices) {
            char line[256];
            std::snprintf(line, sizeof line, "device %u (%s): %lld spp (%.1f%%) in %d chunk(s), %.2f s, %s",
                          d.index, d.name.c_str(), (long long)d.spp,
                          film.spp > 0 ? 100.0 * double(d.spp) / double(film.spp) : 0.0, d.chunks, d.seconds,
                          FormatSampleRate(d.samplesPerSecond).c_str());
            Info(line);
        }

        const KernelVariant variant = multi    ? multi->VariantFor(settings, camera)
                                      : tracer ? tracer->VariantFor(settings, camera)
                                               : KernelVariant{};
        const RunInfo run{.scene = o.scene, .frame = plan.frame, .width = width, .height = height,
                          .seed = o.seed, .maxDepth = o.maxDepth, .integrator = o.integrator,
                          .kernel = wavefront ? std::string("wavefront") : variant.Name(),
                          .geometry = GeometryPlacementName(variant.geometry),
                          .geometryRequested = o.geometry,
                          .regeneratePaths = !wavefront && variant.regeneratePaths,
                          .sampler = o.sampler, .lightSampling = o.lightSampling,
                          .device = deviceNames,
                          .interrupted = gInterrupted.load(),
                          .devices = shared.devices, .schedule = shared.schedule,
                          .chunkSpp = shared.chunkSpp};
        WriteOutputs(plan, film, ExrMetadataFor(run, film, stats), o.sampler == "independent");
        if (!plan.stats.empty()) {
            WriteStatsFile(plan.stats, run, film, stats);
            Info("wrote " + plan.stats);
        }
        if (stats.nonFiniteSamples > 0) {
            Warning(std::to_string(stats.nonFiniteSamples) +
                    " non-finite samples were dropped from the film");
        }
        if (gInterrupted.load()) {
            Warning("interrupted: wrote frame " + std::to_string(plan.frame) + " with " +
                    std::to_string(film.spp) + " spp");
            return 130;
        }
    }
    uint32_t validationErrors = 0;
    for (const auto& c : contexts) validationErrors += c->ValidationErrors();
    if (o.validate && validationErrors > 0) {
        std::fprintf(stderr, "aperture: error: %u Vulkan validation error(s)\n", validationErrors);
        return 1;
    }
    return 0;
}

}  // namespace aperture
