#include "tracer/render/stats_file.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "tracer/io/atomic_file.h"
#include "tracer/util/json_writer.h"

namespace aperture {

namespace {

double SamplesPerSecond(const FilmSums& film, const RenderStats& stats) {
    const double samples = double(film.spp) * double(film.width) * double(film.height);
    return stats.seconds > 0.0 ? samples / stats.seconds : 0.0;
}

}  // namespace

ExrMetadata ExrMetadataFor(const RunInfo& run, const FilmSums& film, const RenderStats& stats) {
    char seconds[32];
    std::snprintf(seconds, sizeof(seconds), "%.3f", stats.seconds);
    ExrMetadata metadata = {
        {"aperture:scene", run.scene},
        {"aperture:frame", std::to_string(run.frame)},
        {"aperture:spp", std::to_string(film.spp)},
        {"aperture:seed", std::to_string(run.seed)},
        {"aperture:max_depth", std::to_string(run.maxDepth)},
        {"aperture:integrator", run.integrator},
        {"aperture:device", run.device},
        {"aperture:seconds", seconds},
        {"aperture:interrupted", run.interrupted ? "true" : "false"},
        {"aperture:sampler", run.sampler},
        {"aperture:light_sampling", run.lightSampling},
        {"aperture:variance",
         run.sampler == "independent"
             ? "variance.* = per-pixel variance of the mean (s^2 / n)"
             : "omitted: under the " + run.sampler +
                   " sampler the samples of a pixel are not independent, so s^2 / n is no estimate "
                   "of the "
                   "error of the mean; render independent replicas (--seed) and use their spread"},
    };
    if (const AdaptiveStats& a = stats.adaptive; a.pilotSpp > 0) {
        metadata.push_back(
            {"aperture:adaptive", "pilot " + std::to_string(a.pilotSpp) +
                                      " spp not in the image; per-pixel samples min " +
                                      std::to_string(a.minCount) + ", median " +
                                      std::to_string(a.medianCount) + ", max " +
                                      std::to_string(a.maxCount)});
    }
    return metadata;
}

std::string StatsJson(const RunInfo& run, const FilmSums& film, const RenderStats& stats) {
    const double samples = double(film.spp) * double(film.width) * double(film.height);
    JsonWriter json;
    json.BeginObject();
    json.Field("scene", run.scene).Field("frame", run.frame);
    json.Field("width", run.width).Field("height", run.height);
    json.Field("device", run.device);
    json.Field("seed", run.seed).Field("max_depth", run.maxDepth);
    json.Field("integrator", run.integrator).Field("kernel_features", run.kernel);
    json.Field("geometry", run.geometry).Field("geometry_requested", run.geometryRequested);
    json.Field("regenerate_paths", run.regeneratePaths);
    json.Field("sampler", run.sampler).Field("light_sampling", run.lightSampling);
    json.Field("spp", film.spp).Field("seconds", stats.seconds);
    // The batches' GPU time from timestamp queries, both integrators (0: not measured).
    json.Field("gpu_seconds", stats.gpuSeconds);
    json.Field("samples_per_second", SamplesPerSecond(film, stats));
    json.Field("rays", stats.rays);
    json.Field("rays_per_second", stats.seconds > 0.0 ? double(stats.rays) / stats.seconds : 0.0);
    json.Field("rays_per_sample", samples > 0.0 ? double(stats.rays) / samples : 0.0);
    json.Field("nonfinite_samples", stats.nonFiniteSamples);
    json.Field("batches", stats.batches);
    json.Field("interrupted", run.interrupted);
    if (const AdaptiveStats& a = stats.adaptive; a.pilotSpp > 0) {
        // --adaptive: spp above is the budget spent, pilot included; the image holds the
        // samples after the pilot, these many per pixel.
        json.Key("adaptive").BeginObject();
        json.Field("pilot_spp", a.pilotSpp);
        json.Field("min_count", a.minCount).Field("median_count", a.medianCount);
        json.Field("max_count", a.maxCount);
        json.EndObject();
    }
    if (!run.devices.empty()) {
        // --devices: each device's share; its samples/s is over its own busy time.
        json.Field("schedule", run.schedule);
        if (run.chunkSpp > 0)
            json.Field("chunk_spp", run.chunkSpp);
        json.Key("devices").BeginArray();
        for (const DeviceShare& d : run.devices) {
            json.BeginObject();
            json.Field("index", d.index).Field("name", d.name);
            json.Field("spp", d.spp)
                .Field("samples", uint64_t(d.spp) * uint64_t(film.width) * uint64_t(film.height));
            json.Field("share", film.spp > 0 ? double(d.spp) / double(film.spp) : 0.0);
            json.Field("chunks", d.chunks).Field("seconds", d.seconds);
            json.Field("samples_per_second", d.samplesPerSecond).Field("rays", d.rays);
            json.EndObject();
        }
        json.EndArray();
    }
    if (!stats.stageSeconds.empty()) {
        // Wavefront: each stage's GPU time, the bytes its kernels name (wavefront_traffic.h)
        // and the time those bytes need at the device's copy bandwidth (its roofline).
        json.Field("bandwidth_bytes_per_second", stats.bandwidth);
        json.Key("stages").BeginArray();
        for (size_t i = 0; i < stats.stageSeconds.size(); ++i) {
            const double bytes = i < stats.stageBytes.size() ? stats.stageBytes[i].second : 0.0;
            json.BeginObject();
            json.Field("name", stats.stageSeconds[i].first);
            json.Field("gpu_seconds", stats.stageSeconds[i].second).Field("bytes", bytes);
            json.Field("roofline_seconds", stats.bandwidth > 0.0 ? bytes / stats.bandwidth : 0.0);
            json.EndObject();
        }
        json.EndArray();
        json.Key("paths_per_iteration").BeginArray();
        for (uint64_t n : stats.pathsPerIteration)
            json.Value(n);
        json.EndArray();
    }
    json.Key("paths_alive_per_bounce").BeginArray();
    for (uint64_t n : stats.PathsAlivePerBounce())
        json.Value(n);
    json.EndArray();
    json.EndObject();
    return json.Text();
}

void WriteStatsFile(const std::string& path, const RunInfo& run, const FilmSums& film,
                    const RenderStats& stats) {
    const std::string text = StatsJson(run, film, stats);
    WriteFileAtomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        if (!out.flush())
            throw std::runtime_error("cannot write " + tmp);
    });
}

}  // namespace aperture
