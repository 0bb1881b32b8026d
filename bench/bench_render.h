// The render every benchmark row times: a real render at a workload users run, built the way
// `aperture render` builds it, so that each row's samples per second is the one the CLI's
// --stats reports for the same flags (bench/check_agreement.py checks that). A row's label
// names the scene file and those flags.
#pragma once

#include <benchmark/benchmark.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_scenes.h"
#include "tracer/kernels/geometry_placement.h"
#include "tracer/kernels/kernel_features.h"
#include "tracer/vk/compute_pipeline.h"

namespace aperture::bench {

/// Resolution and samples per pixel of every row: 800x800 at 256 spp on GPUs, 400x400 at
/// 16 spp on CPU devices (lavapipe); APERTURE_BENCH_RES and APERTURE_BENCH_SPP override.
struct Workload {
    int res = 0;
    int64_t spp = 0;
};
Workload DefaultWorkload();

/// What a row varies; everything left unset is the CLI's default.
struct Variant {
    bool wavefront = false;
    std::optional<uint32_t> compaction;  // gpu::kCompaction*; unset: DefaultCompaction
    bool materialSort = false;
    KernelChoice kernel = KernelChoice::Auto;
    std::optional<GeometryPlacement> geometry;  // unset: auto, as the CLI picks it
    RegenerateChoice regenerate = RegenerateChoice::Auto;
    uint32_t maxDepth = 8;
    uint32_t pathSlots = 0;      // wavefront; 0: its default
    std::optional<int64_t> spp;  // unset: the workload's
};

/// The `aperture render` flags of the same render (without the scene and outputs).
std::string CliFlags(const Variant& v, const Workload& w);

/// Times renders of `scene` as the variant asks: one untimed render of the same size (drivers
/// may compile on first dispatch, GPUs clock up under load), then one render per iteration; manual
/// time = the render's wall time of its batches (RenderStats::seconds, what the CLI's
/// samples_per_second divides by), with samples_per_second, gpu_seconds, rays_per_sample and, for
/// the wavefront, each stage's share of GPU time and its time over its roofline (bytes at the
/// device's copy bandwidth).
void RunRenderRow(benchmark::State& state, const BenchScene& scene, const Variant& v);

/// The driver's statistics of a kernel as counters (prefix + "register_count", ...), where the
/// device reports them (vk::ComputePipeline::Statistics, VK_KHR_pipeline_executable_properties):
/// register pressure beside the rate. Megakernel rows and BM_CeilingRatio carry them.
void AddStatisticCounters(benchmark::State& state, const std::string& prefix,
                          const std::vector<vk::PipelineStatistic>& stats);

/// Registers RunRenderRow under `name` (manual time, milliseconds).
void RegisterRenderRow(const std::string& name, std::function<BenchScene()> scene,
                       const Variant& v);

}  // namespace aperture::bench
