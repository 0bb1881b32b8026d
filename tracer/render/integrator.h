// One interface for the three integrators: the megakernel, the wavefront and the megakernel on
// several devices, each in its own folder under tracer/integrators/. `aperture render` and
// `aperture view` make one with MakeIntegrator (tracer/integrators/integrator_factory.h, the one
// place that knows all three) and check their flags against its IntegratorSupport before any
// work starts (the options table, apps/render_options.cpp, is that one check), so a setting an
// integrator does not honour is an error naming it, never silently ignored. Each integrator's table
// of what it supports sits in its own *_integrator.cpp: teaching an integrator a feature is one
// line there.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tracer/model/gpu_scene.h"
#include "tracer/render/batching.h"
#include "tracer/render/device_share.h"
#include "tracer/render/film_sums.h"
#include "tracer/render/geometry_placement.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/render_stats.h"
#include "tracer/scene/camera.h"
#include "tracer/vk/context.h"

namespace aperture {

enum class IntegratorKind {
    Megakernel,   // one thread runs whole paths (path_tracer.h)
    Wavefront,    // one kernel per stage over queues of paths (wavefront_tracer.h)
    MultiDevice,  // the megakernel on several devices, one thread each (multi_device_render.h)
};

/// "megakernel", "wavefront", "multi-device".
const char* IntegratorKindName(IntegratorKind kind);

/// The settings beyond the common ones (size, samples, time limit, seed, depth, path or
/// direct) that an integrator honours. A setting it lacks must stay at its default, which asks
/// for nothing: RenderSettings' kernel Auto, geometry Storage, regenerate Auto; no material
/// sort; a scene without motion; the independent sampler, area light sampling. The compaction has
/// no neutral value, so only the caller knows whether one was asked for (the CLI checks the flag).
struct IntegratorSupport {
    bool kernelChoice = false;       // RenderSettings::kernel (--kernel)
    bool geometryPlacement = false;  // RenderSettings::geometry (--geometry)
    bool regenerate = false;         // RenderSettings::regenerate (--regenerate)
    bool compaction = false;         // RenderSettings::compaction (--compaction)
    bool materialSort = false;       // IntegratorConfig::materialSort (--material-sort)
    bool pathSlots = false;          // RenderSettings::wavefrontPaths (--path-slots)
    bool motionBlur = false;         // a GpuSceneData with motion (--motion-blur)
    bool sampler = false;            // RenderSettings::sampler (--sampler)
    bool lightSampling = false;      // RenderSettings::lightSampling (--light-sampling)
};

/// What a render ran, for the log, the stats file and the EXR header.
struct IntegratorReport {
    std::string kernel;  // "wavefront", or the megakernel's KernelVariant::Name()
    GeometryPlacement geometry = GeometryPlacement::Storage;  // read from, after any fallback
    bool regeneratePaths = false;
    std::vector<std::string> notes;  // info lines: stage times, material bins, device shares
    // Multi-device: what each device rendered, the schedule and its chunk (empty otherwise).
    std::vector<DeviceShare> devices;
    std::string schedule;
    int64_t chunkSpp = 0;
};

class Integrator {
public:
    virtual ~Integrator() = default;

    virtual IntegratorKind Kind() const = 0;
    /// Its table (the same as SupportOf(Kind()) in integrator_factory.h).
    virtual IntegratorSupport Support() const = 0;

    /// Renders one image: sample indices [settings.firstSample, + settings.spp), fewer with a
    /// time limit or when *stop becomes true (checked after each batch; stop may be null).
    /// progress (may be empty) gets the samples per pixel done and the seconds so far. Throws
    /// std::invalid_argument for a setting this integrator does not honour.
    virtual FilmSums Render(const RenderSettings& settings, const CameraBasis& camera,
                            const ProgressFn& progress, const std::atomic<bool>* stop,
                            RenderStats* stats) = 0;

    /// What Render ran with these settings; the notes describe `stats` of that render.
    virtual IntegratorReport Report(const RenderSettings& settings, const CameraBasis& camera,
                                    const RenderStats& stats) const = 0;
};

}  // namespace aperture
