// The hard-coded ceiling kernel (../shared/reference/ceiling/pt.comp, a throw-away Cornell box
// written into the shader) beside Aperture's megakernel in the same process and the same
// benchmark iteration, so that every results file carries the ratio the performance target is set
// in: Aperture's samples/s over the ceiling's, on the same device, at the same resolution, spp and
// depth. Each iteration renders with both, one after the other; the counters are the two
// rates and aperture_over_ceiling. The ceiling's SPIR-V is compiled at build time when the
// reference is present (bench/CMakeLists.txt), or named by APERTURE_CEILING_SPV at run time;
// without it the rows are skipped with a message saying so. The ceiling's code is not part of
// the project: only its compiled kernel is loaded, as its own host does (host.cpp: bindings
// 0 = vec4 per pixel, 1 = uint rays per pixel; push constants width, height, frame, depth;
// 8x8 workgroups; one dispatch per sample).
#include "bench/ceiling_bench.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "bench/bench_render.h"
#include "bench/bench_scenes.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/compute_pipeline.h"
#include "tracer/vk/gpu_timer.h"
#include "tracer/vk/spirv_file.h"

namespace aperture::bench {
namespace {

std::string CeilingSpirvPath() {
    if (const char* env = std::getenv("APERTURE_CEILING_SPV"); env && *env)
        return env;
#ifdef APERTURE_CEILING_SPV
    return APERTURE_CEILING_SPV;
#else
    return {};
#endif
}

// The ceiling kernel's pipeline and film; Render returns its seconds for `spp` samples per
// pixel (GPU timestamps where the queue has them, else the submit's wall time).
class Ceiling {
public:
    Ceiling(vk::Context& ctx, const std::vector<uint32_t>& spirv, uint32_t width, uint32_t height)
        : ctx_(ctx),
          width_(width),
          height_(height),
          pipeline_(ctx, spirv, 2, 16),
          accum_(ctx, VkDeviceSize(width) * height * 16,
                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                 vk::MemoryKind::Device),
          rays_(ctx, VkDeviceSize(width) * height * 4,
                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                    VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                vk::MemoryKind::Device),
          timer_(ctx) {
        const VkBuffer buffers[] = {accum_.Handle(), rays_.Handle()};
        pipeline_.BindBuffers(buffers);
    }

    double Render(uint32_t firstFrame, uint32_t spp, uint32_t depth, uint64_t* rays) {
        const auto start = std::chrono::steady_clock::now();
        ctx_.Submit([&](VkCommandBuffer cmd) {
            vkCmdFillBuffer(cmd, accum_.Handle(), 0, VK_WHOLE_SIZE, 0);
            vkCmdFillBuffer(cmd, rays_.Handle(), 0, VK_WHOLE_SIZE, 0);
            VkMemoryBarrier fill{
                .sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
                .srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
                .dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
            vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &fill, 0, nullptr, 0,
                                 nullptr);
            if (timer_.Supported())
                timer_.Begin(cmd);
            VkMemoryBarrier between{
                .sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
                .srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT,
                .dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT};
            for (uint32_t f = 0; f < spp; ++f) {
                const uint32_t push[4] = {width_, height_, firstFrame + f, depth};
                pipeline_.Dispatch(cmd, push, (width_ + 7) / 8, (height_ + 7) / 8);
                vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                                     VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &between, 0,
                                     nullptr, 0, nullptr);
            }
            if (timer_.Supported())
                timer_.End(cmd);
        });
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (rays) {
            std::vector<uint32_t> perPixel(size_t(width_) * height_);
            vk::DownloadBuffer(ctx_, rays_, perPixel.data(), perPixel.size() * 4);
            *rays = 0;
            for (uint32_t r : perPixel)
                *rays += r;
        }
        return timer_.Supported() ? timer_.Seconds() : wall;
    }

    std::vector<vk::PipelineStatistic> PipelineStatistics() const { return pipeline_.Statistics(); }

private:
    vk::Context& ctx_;
    uint32_t width_, height_;
    vk::ComputePipeline pipeline_;
    vk::Buffer accum_, rays_;
    vk::GpuTimer timer_;
};

// One iteration: `spp` samples per pixel of the ceiling, then of Aperture's megakernel on
// `scene` with the default choices (--kernel auto, --geometry auto, --regenerate auto), the
// build a user gets.
void RunCeilingRatio(benchmark::State& state, const Scene& scene, uint32_t depth) {
    const std::string path = CeilingSpirvPath();
    const std::vector<uint32_t> spirv =
        path.empty() ? std::vector<uint32_t>{} : vk::ReadSpirvFile(path);
    if (spirv.empty()) {
        state.SkipWithError(
            ("no ceiling kernel: " +
             (path.empty() ? std::string("../shared/reference/ceiling/pt.comp was absent at "
                                         "build time and APERTURE_CEILING_SPV is unset")
                           : "cannot read SPIR-V from " + path))
                .c_str());
        return;
    }
    const Workload workload = DefaultWorkload();  // bench_render.h: a render users run
    const int res = workload.res;
    const int spp = int(workload.spp);
    vk::Context& ctx = vk::DefaultContext();
    Ceiling ceiling(ctx, spirv, uint32_t(res), uint32_t(res));
    MegakernelRenderer tracer(ctx, BuildGpuScene(scene, 0));
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, res, res);
    // Untimed first renders of both: drivers may compile a pipeline on its first dispatch.
    ceiling.Render(0xffff0000u, 1, depth, nullptr);
    RenderSettings warmUp{
        .width = res, .height = res, .spp = 1, .seed = 0xffffffffu, .maxDepth = depth};
    tracer.Render(warmUp, camera, {}, nullptr, nullptr);
    AddStatisticCounters(state, "ceiling_", ceiling.PipelineStatistics());
    AddStatisticCounters(state, "aperture_", tracer.PipelineStatistics(warmUp, camera));
    state.SetLabel(tracer.VariantFor(warmUp, camera).Name());
    double ceilingSeconds = 0.0, apertureSeconds = 0.0;
    uint64_t ceilingRays = 0, apertureRays = 0;
    uint32_t seed = 0;
    for (auto _ : state) {
        uint64_t rays = 0;
        const double c = ceiling.Render(seed * uint32_t(spp), uint32_t(spp), depth, &rays);
        ceilingRays += rays;
        RenderSettings s{
            .width = res, .height = res, .spp = spp, .seed = seed++, .maxDepth = depth};
        RenderStats stats;
        tracer.Render(s, camera, {}, nullptr, &stats);
        const double a = stats.gpuSeconds > 0.0 ? stats.gpuSeconds : stats.seconds;
        apertureRays += stats.rays;
        ceilingSeconds += c;
        apertureSeconds += a;
        state.SetIterationTime(a + c);
    }
    const double samples = double(res) * res * spp * double(state.iterations());
    state.counters["ceiling_samples_per_second"] = samples / ceilingSeconds;
    state.counters["aperture_samples_per_second"] = samples / apertureSeconds;
    state.counters["aperture_over_ceiling"] = ceilingSeconds / apertureSeconds;
    state.counters["ceiling_rays_per_sample"] = double(ceilingRays) / samples;
    state.counters["aperture_rays_per_sample"] = double(apertureRays) / samples;
}

// The ceiling's own scene in the scene format (bench/scenes/ceiling_cornell.txt): the like
// for like comparison beside the sample scene's.
Scene CeilingCornell() {
    return LoadScene(APERTURE_SOURCE_DIR "/bench/scenes/ceiling_cornell.txt");
}

}  // namespace

void RegisterCeilingBenchmarks() {
    for (uint32_t depth : {8u}) {
        const std::string d = "/depth:" + std::to_string(depth);
        benchmark::RegisterBenchmark(
            ("BM_CeilingRatio/sample_closed" + d).c_str(),
            [=](benchmark::State& s) { RunCeilingRatio(s, SampleClosed(), depth); })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(
            ("BM_CeilingRatio/ceiling_cornell" + d).c_str(),
            [=](benchmark::State& s) { RunCeilingRatio(s, CeilingCornell(), depth); })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    }
}

}  // namespace aperture::bench
