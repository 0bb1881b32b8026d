// Wavefront integrator throughput on the default Vulkan device, per compaction variant, with
// the megakernel on the same scenes for the ratio. Manual time: the wavefront's GPU time from
// timestamp queries (sum of its stages); the megakernel's is its batches' wall time
// (RenderStats::seconds, as in megakernel_bench.cpp); both also report wall_seconds, the same
// definition for both, which is what bench/NOTES.md compares. Run:
//   build/bench/aperture_wavefront_bench --benchmark_out_format=json
//       --benchmark_out=bench/results/DEVICE_DATE_wavefront.json
// APERTURE_BENCH_RES (default 800), APERTURE_BENCH_SPP (default 1) as in megakernel_bench;
// APERTURE_BENCH_PATHS: wavefront path slots (default 0 = min(samples of a batch, 2^20)).
// The material sort is a second dimension, at depth 8 only (to keep the sweep short):
// BM_Wavefront/COMPACTION/sort:bin/SCENE/depth:8 beside BM_Wavefront/COMPACTION/SCENE/depth:8
// (sort off), on the sample scene, the open sample and scenes/materials.txt (every bin).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "bench/bench_scenes.h"
#include "shaders/shared/gpu_types.h"
#include "shaders/wavefront/wf_types.h"
#include "tracer/render/path_tracer.h"
#include "tracer/render/wavefront_tracer.h"
#include "tracer/scene/parser.h"

namespace aperture::bench {
namespace {

// compaction < 0: the megakernel; sort: gpu::kMaterialSort* (wavefront only).
void Run(benchmark::State& state, const Scene& scene, int compaction, uint32_t sort, uint32_t maxDepth) {
    const int res = EnvInt("APERTURE_BENCH_RES", 800);
    const int spp = EnvInt("APERTURE_BENCH_SPP", 1);
    const GpuSceneData gpuScene = BuildGpuScene(scene, 0);
    std::unique_ptr<PathTracer> mega;
    std::unique_ptr<WavefrontTracer> wave;
    if (compaction < 0) {
        mega = std::make_unique<PathTracer>(vk::DefaultContext(), gpuScene);
    } else {
        wave = std::make_unique<WavefrontTracer>(vk::DefaultContext(), gpuScene);
        wave->SetMaterialSort(sort);
    }
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, res, res);
    auto render = [&](RenderSettings s, RenderStats* stats) {
        s.compaction = uint32_t(std::max(compaction, 0));
        s.wavefrontPaths = uint32_t(EnvInt("APERTURE_BENCH_PATHS", 0));
        if (mega) return mega->Render(s, camera, {}, nullptr, stats);
        return wave->Render(s, camera, {}, nullptr, stats);
    };
    // One untimed render first: drivers may compile the pipelines on their first dispatch.
    RenderSettings warmUp{.width = res, .height = res, .spp = 1, .seed = 0xffffffffu, .maxDepth = maxDepth};
    render(warmUp, nullptr);
    uint64_t rays = 0, samples = 0;
    double wall = 0.0, gpu = 0.0, compact = 0.0, sortSeconds = 0.0, shade = 0.0;
    std::vector<uint64_t> perIteration;
    uint32_t seed = 0;
    for (auto _ : state) {
        RenderSettings s{.width = res, .height = res, .spp = spp, .seed = seed++, .maxDepth = maxDepth};
        // One batch for the whole iteration, so each iteration is the same work.
        s.targetBatchSeconds = 1e9;
        RenderStats stats;
        render(s, &stats);
        const double t = mega ? stats.seconds : (stats.gpuSeconds > 0.0 ? stats.gpuSeconds : stats.seconds);
        state.SetIterationTime(t);
        wall += stats.seconds;
        gpu += stats.gpuSeconds;
        for (const auto& [name, seconds] : stats.stageSeconds) {
            if (name == "compact") compact += seconds;
            if (name == "sort") sortSeconds += seconds;
            if (name == "shade") shade += seconds;
        }
        if (perIteration.size() < stats.pathsPerIteration.size()) perIteration.resize(stats.pathsPerIteration.size());
        for (size_t i = 0; i < stats.pathsPerIteration.size(); ++i) perIteration[i] += stats.pathsPerIteration[i];
        rays += stats.rays;
        samples += uint64_t(res) * uint64_t(res) * uint64_t(spp);
    }
    state.counters["samples_per_second"] = benchmark::Counter(double(samples), benchmark::Counter::kIsRate);
    state.counters["rays_per_second"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
    state.counters["rays_per_sample"] = double(rays) / double(samples);
    state.counters["wall_seconds"] = wall / double(state.iterations());
    state.counters["wall_samples_per_second"] = double(samples) / wall;
    if (wave) {
        state.counters["compaction_share"] = gpu > 0.0 ? compact / gpu : 0.0;
        state.counters["sort_share"] = gpu > 0.0 ? sortSeconds / gpu : 0.0;  // the scatter kernel
        state.counters["shade_share"] = gpu > 0.0 ? shade / gpu : 0.0;
        state.counters["bytes_per_path"] =
            WavefrontTracer::kBytesPerPath + (sort != gpu::kMaterialSortOff ? WavefrontTracer::kSortBytesPerPath : 0);
        // Paths in flight in the first iterations, as a fraction of the first one.
        for (size_t i = 1; i < std::min<size_t>(perIteration.size(), 9); ++i) {
            state.counters["alive_it" + std::to_string(i)] = double(perIteration[i]) / double(perIteration[0]);
        }
    }
}

void Register(const std::string& name, const Scene& scene, int compaction, uint32_t sort, uint32_t depth) {
    benchmark::RegisterBenchmark(name.c_str(), [scene, compaction, sort, depth](benchmark::State& s) {
        Run(s, scene, compaction, sort, depth);
    })->UseManualTime()->Unit(benchmark::kMillisecond);
}

void RegisterAll() {
    const std::pair<const char*, Scene> scenes[] = {
        {"sample_closed", SampleClosed()},
        {"sample_open", SampleOpen()},
        {"materials", LoadScene(APERTURE_SOURCE_DIR "/scenes/materials.txt")}};
    for (uint32_t depth : {1u, 8u, 32u}) {
        for (const auto& [sceneName, scene] : scenes) {
            const bool materials = std::string(sceneName) == "materials";
            if (materials && depth != 8) continue;
            const std::string suffix = std::string("/") + sceneName + "/depth:" + std::to_string(depth);
            Register("BM_MegakernelRef" + suffix, scene, -1, gpu::kMaterialSortOff, depth);
            for (uint32_t c = 0; c < gpu::kCompactionCount; ++c) {
                const std::string name = std::string("BM_Wavefront/") + CompactionName(c);
                Register(name + suffix, scene, int(c), gpu::kMaterialSortOff, depth);
                if (depth == 8 && c != gpu::kCompactionNone) {
                    Register(name + "/sort:bin" + suffix, scene, int(c), gpu::kMaterialSortBin, depth);
                }
            }
        }
    }
}

}  // namespace
}  // namespace aperture::bench

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    aperture::bench::RegisterAll();
    benchmark::AddCustomContext("device", aperture::vk::DefaultContext().Info().name);
    benchmark::AddCustomContext("driver", aperture::vk::DefaultContext().Info().driver);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
