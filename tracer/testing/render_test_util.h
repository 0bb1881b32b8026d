// What the integrators' GPU tests share: one render of a scene's first frame and what it read
// back (the film and the counters). A template over the tracer, MegakernelRenderer or
// WavefrontRenderer (both have the same Render), since this folder sits below the integrators.
#pragma once

#include "tracer/render/film_sums.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/render_stats.h"
#include "tracer/scene/camera.h"
#include "tracer/scene/scene.h"

namespace aperture::testing {

struct RenderResult {
    FilmSums film;
    RenderStats stats;
};

/// Renders frame 0 of scene's camera at the settings' size, without progress or stop.
template <class Tracer>
RenderResult RenderAndReadBack(Tracer& tracer, const Scene& scene, const RenderSettings& s) {
    RenderResult r;
    r.film = tracer.Render(s, ComputeCameraBasis(scene.camera, 0, s.width, s.height), {}, nullptr,
                           &r.stats);
    return r;
}

}  // namespace aperture::testing
