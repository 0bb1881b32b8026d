#include "validation/render_harness.h"

#include <stdexcept>

#include "tracer/kernels/sampler_choice.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/render/film.h"
#include "tracer/scene/camera.h"
#include "validation/glsl_harness.h"

namespace aperture::validation {

std::string Estimator::Name() const {
    return std::string(SamplerName(sampler)) + "/" + LightSamplingName(lightSampling);
}

Estimate ToEstimate(const FilmSums& film) {
    Estimate e;
    e.mean = FilmMean(film);
    e.varianceOfMean = FilmVarianceOfMean(film);
    e.samplesPerPixel = double(film.spp);
    return e;
}

Estimate ReplicaEstimate(const std::vector<FilmSums>& replicas) {
    if (replicas.size() < 2)
        throw std::invalid_argument("ReplicaEstimate: needs at least two replicas");
    const double r = double(replicas.size());
    std::vector<ImageRGB> means;
    for (const FilmSums& f : replicas)
        means.push_back(FilmMean(f));
    Estimate e;
    e.mean = MakeImageRGB(means[0].width, means[0].height);
    ImageRGB variance = e.mean;
    for (size_t i = 0; i < e.mean.rgb.size(); ++i) {
        double sum = 0.0, sumSq = 0.0;
        for (const ImageRGB& m : means) {
            sum += m.rgb[i];
            sumSq += double(m.rgb[i]) * m.rgb[i];
        }
        const double mean = sum / r;
        e.mean.rgb[i] = float(mean);
        variance.rgb[i] = float(std::max(0.0, (sumSq - r * mean * mean) / (r - 1.0)) / r);
    }
    e.varianceOfMean = variance;
    e.samplesPerPixel = r;
    return e;
}

SceneRenderer::SceneRenderer(const Scene& scene)
    : scene_(scene),
      tracer_(std::make_unique<MegakernelRenderer>(TestContext(), BuildGpuScene(scene, 0))) {}

RenderOutput SceneRenderer::RenderOnce(int res, int64_t spp, uint32_t seed, uint32_t maxDepth,
                                       const Estimator& e) {
    RenderSettings s{.width = res,
                     .height = res,
                     .spp = spp,
                     .seed = seed,
                     .maxDepth = maxDepth,
                     .sampler = e.sampler,
                     .lightSampling = e.lightSampling};
    RenderOutput out;
    out.film =
        tracer_->Render(s, ComputeCameraBasis(scene_.camera, 0, res, res), {}, nullptr, &out.stats);
    out.estimate = ToEstimate(out.film);
    return out;
}

RenderOutput SceneRenderer::Render(int res, int64_t spp, uint32_t seed, uint32_t maxDepth,
                                   const Estimator& e) {
    if (e.sampler == gpu::kSamplerIndependent)
        return RenderOnce(res, spp, seed, maxDepth, e);
    const int64_t each = std::max<int64_t>(1, spp / kReplicas);
    std::vector<FilmSums> films;
    RenderOutput out;
    for (int r = 0; r < kReplicas; ++r) {
        RenderOutput one =
            RenderOnce(res, each, seed * uint32_t(kReplicas) + uint32_t(r), maxDepth, e);
        if (r == 0) {
            out.film = one.film;
            out.stats = one.stats;
        } else {
            for (size_t i = 0; i < out.film.sum.size(); ++i) {
                out.film.sum[i] += one.film.sum[i];
                out.film.sumSq[i] += one.film.sumSq[i];
            }
            out.film.spp += one.film.spp;
            out.stats.rays += one.stats.rays;
            out.stats.nonFiniteSamples += one.stats.nonFiniteSamples;
            out.stats.seconds += one.stats.seconds;
        }
        films.push_back(std::move(one.film));
    }
    out.estimate = ReplicaEstimate(films);
    return out;
}

RenderOutput RenderScene(const Scene& scene, int res, int64_t spp, uint32_t seed, uint32_t maxDepth,
                         const Estimator& estimator) {
    return SceneRenderer(scene).Render(res, spp, seed, maxDepth, estimator);
}

}  // namespace aperture::validation
