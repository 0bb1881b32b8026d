// Renders scenes on the test process's Vulkan device and hands back the film as an
// Estimate (mean and variance of the mean), for the analytic-scene, determinism and
// convergence tests.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/scene/scene.h"
#include "validation/image_compare.h"

namespace aperture::validation {

struct RenderOutput {
    FilmSums film;
    RenderStats stats;
    Estimate estimate;
};

/// Which estimator renders: the sampler and the light sampling (tracer/kernels/sampler_choice.h).
struct Estimator {
    uint32_t sampler = gpu::kSamplerIndependent;
    uint32_t lightSampling = gpu::kLightSamplingArea;
    std::string Name() const;  // "sobol/solid-angle"
};

/// Independent replicas a non-independent sampler's estimate is made of.
constexpr int kReplicas = 16;

/// Renders `scene` at res x res (square: the validation scenes use RES n n). With the
/// independent sampler, one render and the per-pixel sample variance. With another sampler,
/// whose samples in a pixel are not independent (so s^2 / n is no error estimate), kReplicas
/// renders of spp / kReplicas samples with seeds seed * kReplicas + r (separate scramblings):
/// the estimate is their mean, its variance the spread of the replica means over kReplicas,
/// and its samplesPerPixel kReplicas (the Welch test's degrees of freedom); the film is
/// their sums added.
RenderOutput RenderScene(const Scene& scene, int res, int64_t spp, uint32_t seed, uint32_t maxDepth,
                         const Estimator& estimator = {});

/// Keeps one MegakernelRenderer (pipeline and scene buffers) for many renders of one scene.
class SceneRenderer {
public:
    explicit SceneRenderer(const Scene& scene);
    RenderOutput Render(int res, int64_t spp, uint32_t seed, uint32_t maxDepth,
                        const Estimator& estimator = {});

private:
    RenderOutput RenderOnce(int res, int64_t spp, uint32_t seed, uint32_t maxDepth,
                            const Estimator& estimator);

    Scene scene_;
    std::unique_ptr<MegakernelRenderer> tracer_;
};

/// Mean and variance-of-mean images of a film, with its sample count.
Estimate ToEstimate(const FilmSums& film);

/// The estimate of independent replicas' films: the mean of their means, the variance of
/// that mean from their spread, samplesPerPixel = the replica count. Needs >= 2 films.
Estimate ReplicaEstimate(const std::vector<FilmSums>& replicas);

}  // namespace aperture::validation
