// The render's record: the --stats JSON file and the metadata stored in the EXR header.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tracer/io/exr_io.h"
#include "tracer/render/device_share.h"
#include "tracer/render/film_sums.h"
#include "tracer/render/render_stats.h"

namespace aperture {

struct RunInfo {
    std::string scene;
    int frame = 0;
    int width = 0;
    int height = 0;
    uint32_t seed = 0;
    uint32_t maxDepth = 0;
    std::string integrator;
    std::string kernel;                   // KernelFeatures::Name() of the pipeline that rendered
    std::string geometry;                 // the placement that ran (after any fallback to storage)
    std::string geometryRequested;        // --geometry as given
    bool regeneratePaths = false;         // the megakernel ran with path regeneration
    std::string sampler = "independent";  // --sampler
    std::string lightSampling = "area";   // --light-sampling
    std::string device;
    bool interrupted = false;
    // --devices: what each device rendered, the schedule and its chunk (empty: one device).
    std::vector<DeviceShare> devices;
    std::string schedule;
    int64_t chunkSpp = 0;
};

ExrMetadata ExrMetadataFor(const RunInfo& run, const FilmSums& film, const RenderStats& stats);

/// JSON with at least seconds, spp, samples_per_second, rays_per_second, nonfinite_samples,
/// paths_alive_per_bounce and device.
std::string StatsJson(const RunInfo& run, const FilmSums& film, const RenderStats& stats);
void WriteStatsFile(const std::string& path, const RunInfo& run, const FilmSums& film,
                    const RenderStats& stats);

}  // namespace aperture
