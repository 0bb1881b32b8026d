// What a render leaves on the film: per-pixel sums from which film.h derives the mean and the
// variance of the mean. Every integrator returns one; the viewer adds them up batch by batch.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace aperture {

/// Per-pixel sums of a render: sum.rgb radiance, sum.a finite samples; sumSq.rgb squares.
struct FilmSums {
    int width = 0;
    int height = 0;
    int64_t spp = 0;  // samples taken per pixel (finite or not)
    std::vector<glm::vec4> sum;
    std::vector<glm::vec4> sumSq;
};

}  // namespace aperture
