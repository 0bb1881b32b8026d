#include "bench/bench_render.h"

#include <cctype>
#include <memory>

#include "bench/bench_scenes.h"
#include "shaders/shared/gpu_types.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/renderers/wavefront/bandwidth.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"
#include "tracer/renderers/wavefront/wf_types.h"
#include "tracer/scene/parser.h"
#include "tracer/vk/context.h"

namespace aperture::bench {

Workload DefaultWorkload() {
    const bool cpu = vk::DefaultContext().Info().type == VK_PHYSICAL_DEVICE_TYPE_CPU;
    return {.res = EnvInt("APERTURE_BENCH_RES", cpu ? 400 : 800),
            .spp = EnvInt("APERTURE_BENCH_SPP", cpu ? 16 : 256)};
}

std::string CliFlags(const Variant& v, const Workload& w) {
    const int64_t spp = v.spp.value_or(w.spp);
    std::string f = "--res " + std::to_string(w.res) + "x" + std::to_string(w.res) + " --spp " +
                    std::to_string(spp) + " --max-depth " + std::to_string(v.maxDepth);
    if (v.wavefront) {
        f += " --integrator-impl wavefront";
        if (v.compaction)
            f += std::string(" --compaction ") + CompactionName(*v.compaction);
        if (v.materialSort)
            f += " --material-sort bin";
        if (v.pathSlots > 0)
            f += " --path-slots " + std::to_string(v.pathSlots);
    } else if (v.regenerate != RegenerateChoice::Auto) {
        f += std::string(" --regenerate ") + RegenerateChoiceName(v.regenerate);
    }
    if (v.kernel != KernelChoice::Auto)
        f += std::string(" --kernel ") + KernelChoiceName(v.kernel);
    if (v.geometry)
        f += std::string(" --geometry ") + GeometryPlacementName(*v.geometry);
    return f;
}

namespace {

// The settings `aperture render` makes of the same flags (apps/render_setup.cpp).
RenderSettings SettingsFor(const Variant& v, const Workload& w, const GpuSceneData& scene,
                           uint32_t seed) {
    const vk::Context& ctx = vk::DefaultContext();
    const int64_t spp = v.spp.value_or(w.spp);
    RenderSettings s{.width = w.res,
                     .height = w.res,
                     .spp = spp,
                     .seed = seed,
                     .maxDepth = v.maxDepth,
                     .kernel = v.kernel,
                     .regenerate = v.regenerate,
                     .samplerSamples = spp};
    if (v.geometry) {
        s.geometry = *v.geometry;
    } else {
        s.geometry = AutoPlacement(ctx.Info().type, scene.shapes.size(), scene.materials.size(),
                                   ctx.Limits());
    }
    if (v.wavefront) {
        s.compaction = v.compaction.value_or(DefaultCompaction(ctx.Info().type));
        s.wavefrontPaths = v.pathSlots;
        s.materialSort = v.materialSort ? gpu::kMaterialSortBin : gpu::kMaterialSortOff;
    }
    return s;
}

}  // namespace

void AddStatisticCounters(benchmark::State& state, const std::string& prefix,
                          const std::vector<vk::PipelineStatistic>& stats) {
    for (const vk::PipelineStatistic& s : stats) {
        std::string name = prefix;
        for (char c : s.name)
            name += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '_';
        state.counters[name] = s.value;
    }
}

void RunRenderRow(benchmark::State& state, const BenchScene& file, const Variant& v) {
    const Workload w = DefaultWorkload();
    vk::Context& ctx = vk::DefaultContext();
    const Scene scene = LoadScene(file.path);
    const GpuSceneData gpuScene = BuildGpuScene(scene, 0);
    std::unique_ptr<MegakernelRenderer> mega;
    std::unique_ptr<WavefrontRenderer> wave;
    if (v.wavefront) {
        wave = std::make_unique<WavefrontRenderer>(ctx, gpuScene);
    } else {
        mega = std::make_unique<MegakernelRenderer>(ctx, gpuScene);
    }
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, w.res, w.res);
    auto render = [&](const RenderSettings& s, RenderStats* stats) {
        if (mega)
            return mega->Render(s, camera, {}, nullptr, stats);
        return wave->Render(s, camera, {}, nullptr, stats);
    };
    // One untimed render of the row's own size: drivers may compile on the first dispatch, and
    // a GPU that idled (or ran a small row) clocks up only under load (on the H100 a 256-spp row
    // after the 1- and 16-spp rows once ran at a third of its speed after a 1-spp warm-up).
    const RenderSettings warmUp = SettingsFor(v, w, gpuScene, 0xffffffffu);
    render(warmUp, nullptr);
    const KernelVariant variant =
        mega ? mega->VariantFor(warmUp, camera) : wave->VariantFor(warmUp, camera);
    state.SetLabel("scene=" + file.path + " flags=" + CliFlags(v, w) + " build=" + variant.Name() +
                   " geometry:" + GeometryPlacementName(variant.geometry));
    uint64_t rays = 0, samples = 0;
    double wall = 0.0, gpu = 0.0;
    std::vector<double> stageSeconds, stageBytes;
    std::vector<std::string> stageNames;
    uint32_t seed = 0;
    for (auto _ : state) {
        const RenderSettings s = SettingsFor(v, w, gpuScene, seed++);
        RenderStats stats;
        const FilmSums film = render(s, &stats);
        state.SetIterationTime(stats.seconds);
        wall += stats.seconds;
        gpu += stats.gpuSeconds;
        rays += stats.rays;
        samples += uint64_t(w.res) * uint64_t(w.res) * uint64_t(film.spp);
        stageSeconds.resize(stats.stageSeconds.size());
        stageBytes.resize(stats.stageSeconds.size());
        stageNames.resize(stats.stageSeconds.size());
        for (size_t i = 0; i < stats.stageSeconds.size(); ++i) {
            stageNames[i] = stats.stageSeconds[i].first;
            stageSeconds[i] += stats.stageSeconds[i].second;
            if (i < stats.stageBytes.size())
                stageBytes[i] += stats.stageBytes[i].second;
        }
    }
    state.counters["samples_per_second"] =
        benchmark::Counter(double(samples), benchmark::Counter::kIsRate);
    state.counters["rays_per_sample"] = double(rays) / double(samples);
    state.counters["wall_seconds"] = wall / double(state.iterations());
    state.counters["gpu_seconds"] = gpu / double(state.iterations());  // 0: no timestamps
    if (gpu > 0.0)
        state.counters["gpu_samples_per_second"] = double(samples) / gpu;
    if (mega)  // the wavefront's kernels are several pipelines: not reported here
        AddStatisticCounters(state, "", mega->PipelineStatistics(warmUp, camera));
    if (wave) {
        const double bandwidth = MeasureCopyBandwidth(ctx);  // after the timed renders
        state.counters["bandwidth_bytes_per_second"] = bandwidth;
        for (size_t i = 0; i < stageNames.size(); ++i) {
            if (stageSeconds[i] <= 0.0)
                continue;
            if (gpu > 0.0)
                state.counters[stageNames[i] + "_share"] = stageSeconds[i] / gpu;
            // GPU time over the time its bytes need at the copy bandwidth: 1 is memory-bound.
            if (bandwidth > 0.0 && stageBytes[i] > 0.0)
                state.counters[stageNames[i] + "_over_roofline"] =
                    stageSeconds[i] / (stageBytes[i] / bandwidth);
        }
    }
}

void RegisterRenderRow(const std::string& name, std::function<BenchScene()> scene,
                       const Variant& v) {
    benchmark::RegisterBenchmark(name.c_str(),
                                 [scene, v](benchmark::State& s) { RunRenderRow(s, scene(), v); })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
}

}  // namespace aperture::bench
