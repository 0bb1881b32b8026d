// Wavefront integrator throughput on the default Vulkan device, per compaction variant, with
// the megakernel on the same scenes for the ratio. Both integrators build their kernels the
// same way (KernelSpecialization) and are timed by the same clock: manual time is the GPU
// time from timestamp queries (RenderStats::gpuSeconds; the batches' wall time on a device
// without timestamps); wall_seconds beside it. Run:
//   build/bench/aperture_wavefront_bench --benchmark_out_format=json
//       --benchmark_out=bench/results/DEVICE_DATE_wavefront.json
// APERTURE_BENCH_RES (default 800), APERTURE_BENCH_SPP (default 1) as in megakernel_bench;
// APERTURE_BENCH_PATHS: wavefront path slots (default 0 = min(samples of a batch, 2^20)).
// Rows (BM_MegakernelRef for the megakernel, BM_Wavefront/COMPACTION for the wavefront):
//   .../SCENE/depth:D          sample_closed, sample_open at depth 1, 8, 32; materials
//                              (scenes/materials.txt) and mesh100k (the sample with a 100k-
//                              triangle OBJ) at depth 8; --kernel auto, storage buffers
//   .../sort:bin/SCENE/depth:8 the material sort (wavefront, not with compaction none)
//   .../geometry:G/sample_closed/depth:8  G = storage, uniform, shared
//   .../kernel:K/sample_closed/depth:8    K = generic, specialized, baked
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "bench/bench_scenes.h"
#include "shaders/shared/gpu_types.h"
#include "tracer/integrators/megakernel/path_tracer.h"
#include "tracer/integrators/wavefront/wavefront_tracer.h"
#include "tracer/integrators/wavefront/wf_types.h"
#include "tracer/scene/parser.h"

namespace aperture::bench {
namespace {

// One row: compaction < 0 is the megakernel; sort: gpu::kMaterialSort* (wavefront only).
struct Row {
    int compaction = -1;
    uint32_t sort = gpu::kMaterialSortOff;
    KernelChoice kernel = KernelChoice::Auto;
    GeometryPlacement geometry = GeometryPlacement::Storage;
};

void Run(benchmark::State& state, const Scene& scene, const Row& row, uint32_t maxDepth) {
    const int res = EnvInt("APERTURE_BENCH_RES", 800);
    const int spp = EnvInt("APERTURE_BENCH_SPP", 1);
    const int compaction = row.compaction;
    const uint32_t sort = row.sort;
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
        s.kernel = row.kernel;
        s.geometry = row.geometry;
        s.wavefrontPaths = uint32_t(EnvInt("APERTURE_BENCH_PATHS", 0));
        if (mega)
            return mega->Render(s, camera, {}, nullptr, stats);
        return wave->Render(s, camera, {}, nullptr, stats);
    };
    // One untimed render first: drivers may compile the pipelines on their first dispatch.
    RenderSettings warmUp{
        .width = res, .height = res, .spp = 1, .seed = 0xffffffffu, .maxDepth = maxDepth};
    render(warmUp, nullptr);
    warmUp.kernel = row.kernel;
    warmUp.geometry = row.geometry;
    const KernelVariant variant =
        mega ? mega->VariantFor(warmUp, camera) : wave->VariantFor(warmUp, camera);
    state.SetLabel(variant.Name() + " geometry:" + GeometryPlacementName(variant.geometry));
    uint64_t rays = 0, samples = 0;
    double wall = 0.0, gpu = 0.0, compact = 0.0, sortSeconds = 0.0, shade = 0.0;
    std::vector<uint64_t> perIteration;
    uint32_t seed = 0;
    for (auto _ : state) {
        RenderSettings s{
            .width = res, .height = res, .spp = spp, .seed = seed++, .maxDepth = maxDepth};
        // One batch for the whole iteration, so each iteration is the same work.
        s.targetBatchSeconds = 1e9;
        RenderStats stats;
        render(s, &stats);
        const double t = stats.gpuSeconds > 0.0 ? stats.gpuSeconds : stats.seconds;
        state.SetIterationTime(t);
        wall += stats.seconds;
        gpu += stats.gpuSeconds;
        for (const auto& [name, seconds] : stats.stageSeconds) {
            if (name == "compact")
                compact += seconds;
            if (name == "sort")
                sortSeconds += seconds;
            if (name == "shade")
                shade += seconds;
        }
        if (perIteration.size() < stats.pathsPerIteration.size())
            perIteration.resize(stats.pathsPerIteration.size());
        for (size_t i = 0; i < stats.pathsPerIteration.size(); ++i)
            perIteration[i] += stats.pathsPerIteration[i];
        rays += stats.rays;
        samples += uint64_t(res) * uint64_t(res) * uint64_t(spp);
    }
    state.counters["samples_per_second"] =
        benchmark::Counter(double(samples), benchmark::Counter::kIsRate);
    state.counters["rays_per_second"] =
        benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
    state.counters["rays_per_sample"] = double(rays) / double(samples);
    state.counters["wall_seconds"] = wall / double(state.iterations());
    state.counters["gpu_seconds"] = gpu / double(state.iterations());  // 0: no timestamps
    state.counters["wall_samples_per_second"] = double(samples) / wall;
    if (wave) {
        state.counters["compaction_share"] = gpu > 0.0 ? compact / gpu : 0.0;
        state.counters["sort_share"] = gpu > 0.0 ? sortSeconds / gpu : 0.0;  // the scatter kernel
        state.counters["shade_share"] = gpu > 0.0 ? shade / gpu : 0.0;
        state.counters["bytes_per_path"] =
            WavefrontTracer::kBytesPerPath +
            (sort != gpu::kMaterialSortOff ? WavefrontTracer::kSortBytesPerPath : 0);
        // Paths in flight in the first iterations, as a fraction of the first one.
        for (size_t i = 1; i < std::min<size_t>(perIteration.size(), 9); ++i) {
            state.counters["alive_it" + std::to_string(i)] =
                double(perIteration[i]) / double(perIteration[0]);
        }
    }
}

// The scene is made when the row runs: the mesh scene writes an OBJ, which rows filtered
// out need not pay for.
void Register(const std::string& name, Scene (*scene)(), const Row& row, uint32_t depth) {
    benchmark::RegisterBenchmark(
        name.c_str(), [scene, row, depth](benchmark::State& s) { Run(s, scene(), row, depth); })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
}

Scene Materials() {
    return LoadScene(APERTURE_SOURCE_DIR "/scenes/materials.txt");
}
Scene Mesh100k() {
    return SampleWithMesh(100000);
}

void RegisterAll() {
    const std::pair<const char*, Scene (*)()> scenes[] = {{"sample_closed", SampleClosed},
                                                          {"sample_open", SampleOpen},
                                                          {"materials", Materials},
                                                          {"mesh100k", Mesh100k}};
    for (uint32_t depth : {1u, 8u, 32u}) {
        for (const auto& [sceneName, scene] : scenes) {
            const bool sampleScene = std::string(sceneName).rfind("sample_", 0) == 0;
            if (!sampleScene && depth != 8)
                continue;
            const std::string suffix =
                std::string("/") + sceneName + "/depth:" + std::to_string(depth);
            Register("BM_MegakernelRef" + suffix, scene, {}, depth);
            for (uint32_t c = 0; c < gpu::kCompactionCount; ++c) {
                const std::string name = std::string("BM_Wavefront/") + CompactionName(c);
                Register(name + suffix, scene, {.compaction = int(c)}, depth);
                if (depth == 8 && c != gpu::kCompactionNone) {
                    Register(name + "/sort:bin" + suffix, scene,
                             {.compaction = int(c), .sort = gpu::kMaterialSortBin}, depth);
                }
            }
        }
    }
    // Geometry placement and kernel build, closed box at depth 8, both integrators.
    const auto closed = SampleClosed;
    for (GeometryPlacement g :
         {GeometryPlacement::Storage, GeometryPlacement::Uniform, GeometryPlacement::Shared}) {
        const std::string dim =
            std::string("/geometry:") + GeometryPlacementName(g) + "/sample_closed/depth:8";
        Register("BM_MegakernelRef" + dim, closed, {.geometry = g}, 8);
        Register("BM_Wavefront/subgroup" + dim, closed,
                 {.compaction = int(gpu::kCompactionSubgroup), .geometry = g}, 8);
    }
    for (KernelChoice k : {KernelChoice::Generic, KernelChoice::Specialized, KernelChoice::Baked}) {
        const std::string dim =
            std::string("/kernel:") + KernelChoiceName(k) + "/sample_closed/depth:8";
        Register("BM_MegakernelRef" + dim, closed, {.kernel = k}, 8);
        Register("BM_Wavefront/subgroup" + dim, closed,
                 {.compaction = int(gpu::kCompactionSubgroup), .kernel = k}, 8);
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
