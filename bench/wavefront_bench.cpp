// The wavefront integrator against the megakernel on the default Vulkan device, every row a
// real render at the workload users run (bench_render.h: 800x800 at 256 spp on GPUs, 400x400
// at 16 spp on CPU devices), both timed by the render's own clock, so a row's
// samples_per_second is what `aperture render --stats` reports for the flags in its label
// (bench/check_agreement.py). Wavefront rows add each stage's share of GPU time and its time
// over its roofline (STAGE_over_roofline: 1 = bound by memory at the copy bandwidth).
// Rows (BM_MegakernelRef for the megakernel, BM_Wavefront for the wavefront):
//   .../defaults/SCENE                each integrator at the CLI's defaults
//   .../defaults/sample_closed/spp:N  N = 1, 16, 256: where launch latency stops mattering
//   .../COMPACTION/SCENE/depth:D      sample_closed and sample_open at depth 1, 8, 32; the
//                                     other scenes at 8 (materials, mesh100k, mesh_scene,
//                                     heavy_shading); the megakernel once per scene and depth
//   .../COMPACTION/sort:bin/SCENE/depth:8   the material sort
//   .../subgroup|scan/slots:N/sample_closed/depth:8   the path pool's size
//   .../geometry:G/sample_closed/depth:8, .../kernel:K/sample_closed/depth:8
// Run:
//   build/bench/aperture_wavefront_bench --benchmark_out_format=json
//       --benchmark_out=bench/results/DEVICE_DATE_wavefront.json
// APERTURE_BENCH_RES and APERTURE_BENCH_SPP override the workload.
#include <benchmark/benchmark.h>

#include <functional>
#include <string>

#include "bench/bench_render.h"
#include "shaders/shared/gpu_types.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"
#include "tracer/renderers/wavefront/wf_types.h"
#include "tracer/vk/context.h"

namespace aperture::bench {
namespace {

void RegisterAll() {
    const std::pair<const char*, std::function<BenchScene()>> scenes[] = {
        {"sample_closed", SampleClosedFile}, {"sample_open", SampleOpenFile},
        {"materials", MaterialsFile},        {"mesh100k", [] { return MeshFile(100000); }},
        {"mesh_scene", MeshSceneFile},       {"heavy_shading", HeavyShadingFile}};
    for (const auto& [name, scene] : scenes) {
        RegisterRenderRow(std::string("BM_MegakernelRef/defaults/") + name, scene, {});
        RegisterRenderRow(std::string("BM_Wavefront/defaults/") + name, scene, {.wavefront = true});
    }
    for (int64_t spp : {1, 16, 256}) {
        const std::string suffix = "/defaults/sample_closed/spp:" + std::to_string(spp);
        RegisterRenderRow("BM_MegakernelRef" + suffix, SampleClosedFile, {.spp = spp});
        RegisterRenderRow("BM_Wavefront" + suffix, SampleClosedFile,
                          {.wavefront = true, .spp = spp});
    }
    for (uint32_t depth : {1u, 8u, 32u}) {
        for (const auto& [sceneName, scene] : scenes) {
            const bool sampleScene = std::string(sceneName).rfind("sample_", 0) == 0;
            if (!sampleScene && depth != 8)
                continue;
            const std::string suffix =
                std::string("/") + sceneName + "/depth:" + std::to_string(depth);
            RegisterRenderRow("BM_MegakernelRef" + suffix, scene, {.maxDepth = depth});
            for (uint32_t c = 0; c < gpu::kCompactionCount; ++c) {
                const std::string name = std::string("BM_Wavefront/") + CompactionName(c);
                RegisterRenderRow(name + suffix, scene,
                                  {.wavefront = true, .compaction = c, .maxDepth = depth});
                if (depth == 8 && c != gpu::kCompactionNone) {
                    RegisterRenderRow(name + "/sort:bin" + suffix, scene,
                                      {.wavefront = true, .compaction = c, .materialSort = true});
                }
            }
        }
    }
    for (uint32_t c : {gpu::kCompactionSubgroup, gpu::kCompactionScan}) {
        for (uint32_t slots : {1u << 18, 1u << 19, 1u << 20, 1u << 21, 1u << 22}) {
            RegisterRenderRow(std::string("BM_Wavefront/") + CompactionName(c) +
                                  "/slots:" + std::to_string(slots) + "/sample_closed/depth:8",
                              SampleClosedFile,
                              {.wavefront = true, .compaction = c, .pathSlots = slots});
        }
    }
    for (GeometryPlacement g :
         {GeometryPlacement::Storage, GeometryPlacement::Uniform, GeometryPlacement::Shared}) {
        const std::string dim =
            std::string("/geometry:") + GeometryPlacementName(g) + "/sample_closed/depth:8";
        RegisterRenderRow("BM_MegakernelRef" + dim, SampleClosedFile, {.geometry = g});
        RegisterRenderRow(
            "BM_Wavefront/subgroup" + dim, SampleClosedFile,
            {.wavefront = true, .compaction = gpu::kCompactionSubgroup, .geometry = g});
    }
    for (KernelChoice k : {KernelChoice::Generic, KernelChoice::Specialized, KernelChoice::Baked}) {
        const std::string dim =
            std::string("/kernel:") + KernelChoiceName(k) + "/sample_closed/depth:8";
        RegisterRenderRow("BM_MegakernelRef" + dim, SampleClosedFile, {.kernel = k});
        RegisterRenderRow("BM_Wavefront/subgroup" + dim, SampleClosedFile,
                          {.wavefront = true, .compaction = gpu::kCompactionSubgroup, .kernel = k});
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
