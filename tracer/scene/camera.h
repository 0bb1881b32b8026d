// The camera model of the 2014 format, on the host: the basis the GPU camera uses, and a
// reference primary-ray generator that tests (and the shader, line for line) follow.
#pragma once

#include <glm/glm.hpp>

#include "tracer/scene/scene.h"

namespace aperture {

/// Everything a primary ray needs, for one keyframe at one output resolution.
/// The image plane sits |VIEW| in front of the eye; row 0 is the top of the image.
struct CameraBasis {
    glm::vec3 eye{0.0f};
    glm::vec3 forward{0.0f};     // normalize(VIEW)
    glm::vec3 right{0.0f};       // normalize(cross(forward, UP))
    glm::vec3 up{0.0f};          // cross(right, forward)
    float viewLength = 1.0f;     // |VIEW|: distance of the image plane
    float tanHalfX = 0.0f;       // tan(FOVY) * W / H at the output resolution
    float tanHalfY = 0.0f;       // tan(FOVY)
    float focusDistance = 0.0f;  // DOF, 0 = pinhole
    float lensRadius = 0.0f;     // world units, in the image plane, 0 = pinhole
};

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f};  // normalized
};

/// Basis for camera keyframe `frame` rendered at width x height. The lens size follows the
/// scene file's RES (camera.width) so previews at another --res keep the same blur.
CameraBasis ComputeCameraBasis(const Camera& camera, int frame, int width, int height);

/// Primary ray through the film point (px, py), in pixels from the top-left corner, with
/// lensDisk a point of the unit disk (ignored for a pinhole).
Ray GeneratePrimaryRay(const CameraBasis& basis, glm::vec2 filmPx, glm::vec2 lensDisk, int width,
                       int height);

}  // namespace aperture
