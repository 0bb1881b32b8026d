// Megakernel throughput on the default Vulkan device, every row a real render at the workload
// users run (bench_render.h: 800x800 at 256 spp on GPUs, 400x400 at 16 spp on CPU devices),
// timed by the render's own clock, so a row's samples_per_second is what
// `aperture render --stats` reports for the flags in its label (bench/check_agreement.py).
// Rows:
//   BM_Megakernel/defaults/SCENE              the CLI's defaults (--kernel auto, --geometry
//                                             auto, --regenerate auto): what a user gets
//   BM_Megakernel/defaults/sample_closed/spp:N  N = 1, 16, 256: where launch latency stops
//                                             mattering
//   BM_Megakernel/KERNEL/SCENE/depth:D        one variable at a time: the kernel build
//                                             (generic, specialized, baked) over depth, closed
//                                             and open box, storage buffers
//   BM_Megakernel/KERNEL/geometry:G/...       where shapes and materials are read from
//   BM_Megakernel/KERNEL/regenerate:R/...     path regeneration off and on
//   BM_Megakernel/KERNEL/materials:N          the material table's size
//   BM_CeilingRatio/...                       against the hard-coded kernel (ceiling_bench.cpp)
// Run:
//   build/bench/aperture_bench --benchmark_out=bench/results/DEVICE_DATE.json
//       --benchmark_out_format=json
// APERTURE_BENCH_RES and APERTURE_BENCH_SPP override the workload.
#include <benchmark/benchmark.h>

#include <string>

#include "bench/bench_render.h"
#include "bench/ceiling_bench.h"
#include "tracer/vk/context.h"

namespace aperture::bench {
namespace {

void RegisterAll() {
    const std::pair<const char*, BenchScene (*)()> defaults[] = {
        {"sample_closed", SampleClosedFile},
        {"sample_open", SampleOpenFile},
        {"materials", MaterialsFile},
        {"mesh_scene", MeshSceneFile},
        {"heavy_shading", HeavyShadingFile}};
    for (const auto& [name, scene] : defaults)
        RegisterRenderRow(std::string("BM_Megakernel/defaults/") + name, scene, {});
    for (int64_t spp : {1, 16, 256}) {
        RegisterRenderRow("BM_Megakernel/defaults/sample_closed/spp:" + std::to_string(spp),
                          SampleClosedFile, {.spp = spp});
    }
    const GeometryPlacement storage = GeometryPlacement::Storage;
    for (KernelChoice kernel :
         {KernelChoice::Generic, KernelChoice::Specialized, KernelChoice::Baked}) {
        const std::string k = std::string("BM_Megakernel/") + KernelChoiceName(kernel) + "/";
        for (uint32_t depth : {1u, 2u, 4u, 8u, 16u, 32u, 64u}) {
            const std::string d = "/depth:" + std::to_string(depth);
            const Variant v{.kernel = kernel, .geometry = storage, .maxDepth = depth};
            RegisterRenderRow(k + "sample_closed" + d, SampleClosedFile, v);
            RegisterRenderRow(k + "sample_open" + d, SampleOpenFile, v);
        }
        for (RegenerateChoice regenerate : {RegenerateChoice::Off, RegenerateChoice::On}) {
            const std::pair<const char*, BenchScene (*)()> boxes[] = {
                {"sample_closed", SampleClosedFile}, {"sample_open", SampleOpenFile}};
            for (const auto& [name, scene] : boxes) {
                RegisterRenderRow(
                    k + "regenerate:" + RegenerateChoiceName(regenerate) + "/" + name + "/depth:8",
                    scene, {.kernel = kernel, .geometry = storage, .regenerate = regenerate});
            }
        }
        if (kernel == KernelChoice::Baked)
            continue;  // the baked kernel's geometry is in its code
        for (GeometryPlacement geometry :
             {GeometryPlacement::Storage, GeometryPlacement::Uniform, GeometryPlacement::Shared}) {
            RegisterRenderRow(
                k + "geometry:" + GeometryPlacementName(geometry) + "/sample_closed/depth:8",
                SampleClosedFile, {.kernel = kernel, .geometry = geometry});
        }
    }
    for (KernelChoice kernel : {KernelChoice::Generic, KernelChoice::Baked}) {
        for (int materials : {9, 64, 1024}) {
            RegisterRenderRow(std::string("BM_Megakernel/") + KernelChoiceName(kernel) +
                                  "/materials:" + std::to_string(materials),
                              [materials] { return MaterialTableFile(materials); },
                              {.kernel = kernel, .geometry = storage});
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
