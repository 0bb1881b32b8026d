// One interface for the renderers, the schedules of paths on a device: the megakernel and the
// wavefront, each in its own folder under tracer/renderers/, and the device scheduler that runs
// either on several devices. (The integrator is the estimator they run, --integrator path or
// direct: RenderSettings::integrator.) `aperture render` and `aperture view` make one with
// MakeRenderer (tracer/renderers/renderer_factory.h, the one place that knows them all); the
// options table (apps/render_options.cpp) checks the flags against its RendererSupport before
// any work starts, so a setting a renderer does not honour is an error naming it, never
// silently ignored. Each renderer's table of what it supports sits in its own .cpp: teaching a
// renderer a feature is one line there.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tracer/model/gpu_scene.h"
#include "tracer/render/batching.h"
#include "tracer/render/device_share.h"
#include "tracer/render/film_sums.h"
#include "tracer/render/render_choices.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/render_stats.h"
#include "tracer/scene/camera.h"
#include "tracer/util/named_choice.h"
#include "tracer/vk/context.h"

namespace aperture {

enum class RendererKind {
    Megakernel,  // one thread runs whole paths (megakernel_renderer.h)
    Wavefront,   // one kernel per stage over queues of paths (wavefront_renderer.h)
};

/// --renderer's names.
inline constexpr std::array<NamedChoice<RendererKind>, 2> kRendererChoices = {{
    {"megakernel", RendererKind::Megakernel},
    {"wavefront", RendererKind::Wavefront},
}};

/// "megakernel", "wavefront".
inline const char* RendererKindName(RendererKind kind) {
    return ChoiceName(kRendererChoices, kind);
}

/// The settings beyond the common ones (size, samples, time limit, seed, depth, path or
/// direct) that a renderer honours. A setting it lacks must stay at its default, which asks
/// for nothing: RenderSettings' kernel Auto, geometry Storage, regenerate Auto; no material
/// sort; a scene without motion; the independent sampler, area light sampling; no adaptive
/// sampling. The compaction has no neutral value, so only the caller knows whether one was
/// asked for (the CLI checks the flag).
struct RendererSupport {
    bool kernelChoice = false;       // RenderSettings::kernel (--kernel)
    bool geometryPlacement = false;  // RenderSettings::geometry (--geometry)
    bool regenerate = false;         // RenderSettings::regenerate (--regenerate)
    bool compaction = false;         // RenderSettings::compaction (--compaction)
    bool materialSort = false;       // RenderSettings::materialSort (--material-sort)
    bool pathSlots = false;          // RenderSettings::wavefrontPaths (--path-slots)
    bool motionBlur = false;         // a GpuSceneData with motion (--motion-blur)
    bool sampler = false;            // RenderSettings::sampler (--sampler)
    bool lightSampling = false;      // RenderSettings::lightSampling (--light-sampling)
    bool adaptive = false;           // RenderSettings::adaptive (--adaptive)
};

/// What a render ran, for the log, the stats file and the EXR header.
struct RenderReport {
    std::string kernel;  // "wavefront", or the megakernel's KernelVariant::Name()
    GeometryPlacement geometry = GeometryPlacement::Storage;  // read from, after any fallback
    bool regeneratePaths = false;
    std::vector<std::string> notes;  // info lines: stage times, material bins, device shares
    // Multi-device: what each device rendered, the schedule and its chunk (empty otherwise).
    std::vector<DeviceShare> devices;
    std::string schedule;
    int64_t chunkSpp = 0;
};

class Renderer {
public:
    virtual ~Renderer() = default;

    virtual RendererKind Kind() const = 0;
    /// Its table (the same as SupportOf(Kind()) in renderer_factory.h).
    virtual RendererSupport Support() const = 0;

    /// Renders one image: sample indices [settings.firstSample, + settings.spp), fewer with a
    /// time limit or when *stop becomes true (checked after each batch; stop may be null).
    /// progress (may be empty) gets the samples per pixel done and the seconds so far.
    virtual FilmSums Render(const RenderSettings& settings, const CameraBasis& camera,
                            const ProgressFn& progress, const std::atomic<bool>* stop,
                            RenderStats* stats) = 0;

    /// What Render ran with these settings; the notes describe `stats` of that render.
    virtual RenderReport Report(const RenderSettings& settings, const CameraBasis& camera,
                                const RenderStats& stats) const = 0;
};

}  // namespace aperture
