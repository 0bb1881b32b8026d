#include "tracer/scene/camera.h"

#include <cmath>

namespace aperture {

CameraBasis ComputeCameraBasis(const Camera& camera, int frame, int width, int height) {
    const CameraFrame& f = camera.frames[frame];
    CameraBasis b;
    b.eye = f.eye;
    b.viewLength = glm::length(f.view);
    b.forward = f.view / b.viewLength;
    b.right = glm::normalize(glm::cross(b.forward, f.up));
    b.up = glm::cross(b.right, b.forward);
    b.tanHalfY = std::tan(glm::radians(camera.fovyDeg));
    b.tanHalfX = b.tanHalfY * float(width) / float(height);
    if (f.dof > 0.0f && f.aperture > 0.0f) {
        // The format author's lens: APERATURE * |VIEW| * tan(fovx) / RES_x world units across,
        // with fovx and RES_x from the scene file so --res does not change the blur.
        const float fileTanHalfX = b.tanHalfY * float(camera.width) / float(camera.height);
        b.focusDistance = f.dof;
        b.lensRadius = 0.5f * f.aperture * b.viewLength * fileTanHalfX / float(camera.width);
    }
    return b;
}

Ray GeneratePrimaryRay(const CameraBasis& b, glm::vec2 filmPx, glm::vec2 lensDisk, int width,
                       int height) {
    const float sx = 2.0f * filmPx.x / float(width) - 1.0f;
    const float sy = 1.0f - 2.0f * filmPx.y / float(height);
    const glm::vec3 onPlane =
        b.eye + b.viewLength * (b.forward + b.right * (b.tanHalfX * sx) + b.up * (b.tanHalfY * sy));
    Ray ray;
    if (b.lensRadius > 0.0f) {
        const glm::vec3 focus = b.eye + glm::normalize(onPlane - b.eye) * b.focusDistance;
        ray.origin = onPlane + b.lensRadius * (b.right * lensDisk.x + b.up * lensDisk.y);
        ray.direction = glm::normalize(focus - ray.origin);
    } else {
        ray.origin = b.eye;
        ray.direction = glm::normalize(onPlane - b.eye);
    }
    return ray;
}

}  // namespace aperture
