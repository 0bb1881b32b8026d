// Checks of a parsed scene that are about what it shows rather than how it is written; the
// caller decides whether to print them (the parser has no notion of "frame being rendered").
#pragma once

#include <string>
#include <vector>

#include "tracer/scene/scene.h"

namespace aperture {

/// One "FILE:LINE:COL: warning: ..." (at the OBJECT header) for each cube or sphere that
/// contains the camera eye of camera frame `frame`: every primary ray then starts inside it,
/// which is usually a mistake (pr15's light box around the eye is the intended exception).
/// Meshes are skipped. `frame` must be a valid camera frame (std::out_of_range otherwise).
std::vector<std::string> EyeInsideObjectWarnings(const Scene& scene, int frame);

/// One "FILE:LINE:COL: warning: ..." (at the later OBJECT header) for each pair of objects
/// that are the same surface in camera frame `frame`: two cubes with the same matrix, two
/// spheres or ellipsoids with the same centre and shape (any rotation), two meshes of the same
/// file with the same matrix. Which one a ray meets is then a tie-break of the renderer's
/// intersection code, so renderers (and devices) may disagree there: the upstream pr11 sample
/// has an absorbing glass sphere and a mirror sphere in one place. Equal within 1e-6 of the
/// matrices' largest entry. `frame` must be a valid camera frame (std::out_of_range otherwise).
std::vector<std::string> CoincidentObjectWarnings(const Scene& scene, int frame);

}  // namespace aperture
