// Megakernel throughput on the default Vulkan device: samples/s and rays/s over sweeps of
// depth, open vs closed scenes and material count, for each way of building the kernel
// (generic, specialized to the scene's features, scene baked in; kernel_features.h), and where
// the generic and specialized kernels read shapes and materials from (storage, uniform or
// shared memory; geometry_placement.h; the label says which ran), and with path regeneration
// on and off (RegenerateChoice; auto picks on for GPUs). Manual time: the GPU time of the
// batches from timestamp queries (RenderStats::gpuSeconds, the clock of wavefront_bench.cpp
// too), their wall time on a device without timestamps; wall_seconds beside it. Run:
//   build/bench/aperture_bench --benchmark_out=bench/results/DEVICE_DATE.json
//       --benchmark_out_format=json
// APERTURE_BENCH_RES (default 800) sets the square resolution, APERTURE_BENCH_SPP (default 1)
// the samples per pixel of one iteration.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "bench/bench_scenes.h"
#include "bench/ceiling_bench.h"
#include "tracer/integrators/megakernel/path_tracer.h"

namespace aperture::bench {
namespace {

void RunMegakernel(benchmark::State& state, const Scene& scene, uint32_t maxDepth,
                   KernelChoice kernel, GeometryPlacement geometry = GeometryPlacement::Storage,
                   RegenerateChoice regenerate = RegenerateChoice::Auto) {
    const int res = EnvInt("APERTURE_BENCH_RES", 800);
    const int spp = EnvInt("APERTURE_BENCH_SPP", 1);
    PathTracer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, res, res);
    // One untimed render first: drivers may compile the pipeline on its first dispatch.
    RenderSettings warmUp{.width = res,
                          .height = res,
                          .spp = 1,
                          .seed = 0xffffffffu,
                          .maxDepth = maxDepth,
                          .kernel = kernel,
                          .geometry = geometry,
                          .regenerate = regenerate};
    tracer.Render(warmUp, camera, {}, nullptr, nullptr);
    const KernelVariant variant = tracer.VariantFor(warmUp, camera);
    state.SetLabel(std::string("geometry:") + GeometryPlacementName(variant.geometry) +
                   " regenerate:" + (variant.regeneratePaths ? "on" : "off"));
    uint64_t rays = 0, samples = 0;
    double wall = 0.0, gpu = 0.0;
    uint32_t seed = 0;
    for (auto _ : state) {
        RenderSettings s{.width = res,
                         .height = res,
                         .spp = spp,
                         .seed = seed++,
                         .maxDepth = maxDepth,
                         .kernel = kernel,
                         .geometry = geometry,
                         .regenerate = regenerate};
        RenderStats stats;
        tracer.Render(s, camera, {}, nullptr, &stats);
        // GPU timestamps, the wavefront bench's clock too; the batches' wall time where the
        // device has none.
        state.SetIterationTime(stats.gpuSeconds > 0.0 ? stats.gpuSeconds : stats.seconds);
        wall += stats.seconds;
        gpu += stats.gpuSeconds;
        rays += stats.rays;
        samples += uint64_t(res) * uint64_t(res) * uint64_t(spp);
    }
    state.counters["samples_per_second"] =
        benchmark::Counter(double(samples), benchmark::Counter::kIsRate);
    state.counters["rays_per_second"] =
        benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
    state.counters["rays_per_sample"] = double(rays) / double(samples);
    state.counters["gpu_seconds"] = gpu / double(state.iterations());  // 0: no timestamps
    state.counters["wall_seconds"] = wall / double(state.iterations());
}

void Register(const std::string& name, KernelChoice kernel, Scene (*scene)(), uint32_t depth) {
    benchmark::RegisterBenchmark(
        ("BM_Megakernel/" + std::string(KernelChoiceName(kernel)) + "/" + name).c_str(),
        [=](benchmark::State& s) { RunMegakernel(s, scene(), depth, kernel); })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
}

void RegisterAll() {
    for (KernelChoice kernel :
         {KernelChoice::Generic, KernelChoice::Specialized, KernelChoice::Baked}) {
        for (uint32_t depth : {1u, 2u, 4u, 8u, 16u, 32u, 64u}) {
            Register("sample_closed/depth:" + std::to_string(depth), kernel, SampleClosed, depth);
            Register("sample_open/depth:" + std::to_string(depth), kernel, SampleOpen, depth);
        }
    }
    // Geometry placement on the closed box at depth 8, storage again so that
    // --benchmark_filter=geometry: runs the three side by side.
    for (KernelChoice kernel : {KernelChoice::Generic, KernelChoice::Specialized}) {
        for (GeometryPlacement geometry :
             {GeometryPlacement::Storage, GeometryPlacement::Uniform, GeometryPlacement::Shared}) {
            benchmark::RegisterBenchmark(
                ("BM_Megakernel/" + std::string(KernelChoiceName(kernel)) +
                 "/geometry:" + GeometryPlacementName(geometry) + "/sample_closed/depth:8")
                    .c_str(),
                [=](benchmark::State& s) { RunMegakernel(s, SampleClosed(), 8, kernel, geometry); })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
        }
    }
    // Path regeneration on and off, closed and open box at depth 8: --benchmark_filter=regenerate:
    for (KernelChoice kernel :
         {KernelChoice::Generic, KernelChoice::Specialized, KernelChoice::Baked}) {
        for (RegenerateChoice regenerate : {RegenerateChoice::Off, RegenerateChoice::On}) {
            for (bool closed : {true, false}) {
                benchmark::RegisterBenchmark(
                    ("BM_Megakernel/" + std::string(KernelChoiceName(kernel)) +
                     "/regenerate:" + RegenerateChoiceName(regenerate) +
                     (closed ? "/sample_closed" : "/sample_open") + "/depth:8")
                        .c_str(),
                    [=](benchmark::State& s) {
                        RunMegakernel(s, closed ? SampleClosed() : SampleOpen(), 8, kernel,
                                      GeometryPlacement::Storage, regenerate);
                    })
                    ->UseManualTime()
                    ->Unit(benchmark::kMillisecond);
            }
        }
    }
    for (KernelChoice kernel : {KernelChoice::Generic, KernelChoice::Baked}) {
        for (int materials : {9, 64, 1024}) {
            benchmark::RegisterBenchmark(("BM_Megakernel/" + std::string(KernelChoiceName(kernel)) +
                                          "/materials:" + std::to_string(materials))
                                             .c_str(),
                                         [=](benchmark::State& s) {
                                             RunMegakernel(s, SampleWithMaterials(materials), 8,
                                                           kernel);
                                         })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
        }
    }
}

}  // namespace
}  // namespace aperture::bench

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    aperture::bench::RegisterAll();
    aperture::bench::RegisterCeilingBenchmarks();
    benchmark::AddCustomContext("device", aperture::vk::DefaultContext().Info().name);
    benchmark::AddCustomContext("driver", aperture::vk::DefaultContext().Info().driver);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
