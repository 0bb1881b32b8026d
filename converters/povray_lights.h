// POV-Ray stand-ins for Aperture's area emitters: light_source arrays whose direct light
// equals (sphere) or converges to (cube, a midpoint quadrature) the emitter's, because POV-Ray
// lights its surfaces analytically only from light_sources (validation notes 4.4 and 4.9).
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "converters/scene_mapping.h"

namespace aperture {

/// Fade distance of the 1/d^2 lights: the relative error of their falloff is (kFade / d)^2.
inline constexpr double kPovFadeDistance = 1e-3;

/// A closed cube or sphere that hides whatever lies inside it (points of an emitter inside
/// an opaque solid never reach a receiver outside it, so their lights are left out).
struct PovOccluder {
    ShapeType shape;
    glm::mat4 toObject;
};

/// light_source text standing in for an emitter of radiance `emission` on a cube or sphere
/// with object-to-world matrix `toWorld`. `samples` is the grid size along the longest edge
/// (at least 2 along every edge, so thin faces half-buried in a wall keep a visible row).
/// `quality` Preview makes each cube face one adaptive area light (one light_source whose
/// sub-lights sit at the same cell centres) instead of one spotlight per cell: the same
/// quadrature where POV-Ray samples every sub-light, far fewer shadow rays where it need not.
std::string PovLightEquivalent(ShapeType shape, const glm::mat4& toWorld, glm::vec3 emission,
                               int samples, const std::vector<PovOccluder>& occluders,
                               NoteList& notes, PovQuality quality = PovQuality::Reference);

/// "<x, y, z>"
std::string PovVec(glm::vec3 v);

}  // namespace aperture
