// Renders scenes on the test process's Vulkan device and hands back the film as an
// Estimate (mean and variance of the mean), for the analytic-scene, determinism and
// convergence tests.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "tracer/render/path_tracer.h"
#include "tracer/scene/scene.h"
#include "validation/image_compare.h"

namespace aperture::validation {

struct RenderOutput {
    FilmSums film;
    RenderStats stats;
    Estimate estimate;
};

/// Renders `scene` at res x res (square: the validation scenes use RES n n).
RenderOutput RenderScene(const Scene& scene, int res, int64_t spp, uint32_t seed, uint32_t maxDepth);

/// Keeps one PathTracer (pipeline and scene buffers) for many renders of one scene.
class SceneRenderer {
public:
    explicit SceneRenderer(const Scene& scene);
    RenderOutput Render(int res, int64_t spp, uint32_t seed, uint32_t maxDepth);

private:
    Scene scene_;
    std::unique_ptr<PathTracer> tracer_;
};

/// Mean and variance-of-mean images of a film, with its sample count.
Estimate ToEstimate(const FilmSums& film);

}  // namespace aperture::validation
