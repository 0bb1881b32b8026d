// What the integrators' GPU tests share: one render of a scene's first frame and what it read
// back (the film and the counters). A template over the tracer, MegakernelRenderer or
// WavefrontRenderer (both have the same Render), since this folder sits below the integrators.
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>

#include "tracer/kernels/kernel_features.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/render/film_sums.h"
#include "tracer/render/render_settings.h"
#include "tracer/render/render_stats.h"
#include "tracer/scene/camera.h"
#include "tracer/scene/scene.h"
#include "tracer/vk/context.h"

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

/// Pixels whose sums or sums of squares differ in any bit; every pixel where the films' sizes
/// differ.
inline size_t DifferingPixels(const FilmSums& a, const FilmSums& b) {
    if (a.sum.size() != b.sum.size())
        return std::max(a.sum.size(), b.sum.size());
    size_t differing = 0;
    for (size_t i = 0; i < a.sum.size(); ++i)
        differing += a.sum[i] != b.sum[i] || a.sumSq[i] != b.sumSq[i];
    return differing;
}

/// Renders frame 0 of `scene` with its baked kernel twice on the default device, without and
/// with walls asked along their thin axis first (BakeChoices::slabAxisFirst, a GPU's choice),
/// and returns DifferingPixels of the two films. Throws std::logic_error where the two renders
/// would run one kernel (the test would compare nothing).
template <class Tracer>
size_t PixelsThatSlabAxisFirstChanges(const Scene& scene, RenderSettings s) {
    const GpuSceneData data = BuildGpuScene(scene, 0);
    Tracer plain(vk::DefaultContext(), data), asking(vk::DefaultContext(), data);
    BakeChoices with = BakeChoicesFor(vk::DefaultContext().Info().type), without = with;
    with.slabAxisFirst = true;
    without.slabAxisFirst = false;
    plain.SetBakeChoices(without);
    asking.SetBakeChoices(with);
    s.kernel = KernelChoice::Baked;
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, s.width, s.height);
    if (plain.VariantFor(s, camera) == asking.VariantFor(s, camera))
        throw std::logic_error("PixelsThatSlabAxisFirstChanges: one kernel twice");
    return DifferingPixels(RenderAndReadBack(plain, scene, s).film,
                           RenderAndReadBack(asking, scene, s).film);
}

}  // namespace aperture::testing
