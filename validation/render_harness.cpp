#include "validation/render_harness.h"

#include "tracer/render/film.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/scene/camera.h"
#include "validation/glsl_harness.h"

namespace aperture::validation {

Estimate ToEstimate(const FilmSums& film) {
    Estimate e;
    e.mean = FilmMean(film);
    e.varianceOfMean = FilmVarianceOfMean(film);
    e.samplesPerPixel = double(film.spp);
    return e;
}

SceneRenderer::SceneRenderer(const Scene& scene)
    : scene_(scene), tracer_(std::make_unique<PathTracer>(TestContext(), BuildGpuScene(scene, 0))) {}

RenderOutput SceneRenderer::Render(int res, int64_t spp, uint32_t seed, uint32_t maxDepth) {
    RenderSettings s{.width = res, .height = res, .spp = spp, .seed = seed, .maxDepth = maxDepth};
    RenderOutput out;
    out.film = tracer_->Render(s, ComputeCameraBasis(scene_.camera, 0, res, res), {}, nullptr, &out.stats);
    out.estimate = ToEstimate(out.film);
    return out;
}

RenderOutput RenderScene(const Scene& scene, int res, int64_t spp, uint32_t seed, uint32_t maxDepth) {
    return SceneRenderer(scene).Render(res, spp, seed, maxDepth);
}

}  // namespace aperture::validation
