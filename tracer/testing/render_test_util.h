// What the integrators' GPU tests share: one render of a scene's first frame and what it read
// back (the film and the counters). A template over the tracer, MegakernelRenderer or
// WavefrontRenderer (both have the same Render), since this folder sits below the integrators.
#pragma once

#include <cstddef>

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

/// Pixels whose sums or sums of squares differ in any bit (films of one size).
inline size_t DifferingPixels(const FilmSums& a, const FilmSums& b) {
    size_t differing = 0;
    for (size_t i = 0; i < a.sum.size() && i < b.sum.size(); ++i)
        differing += a.sum[i] != b.sum[i] || a.sumSq[i] != b.sumSq[i];
    return differing;
}

}  // namespace aperture::testing
