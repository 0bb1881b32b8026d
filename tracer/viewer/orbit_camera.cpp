#include "tracer/viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace aperture::viewer {

namespace {

constexpr float kRadiansPerPixel = 0.25f * 3.14159265f / 180.0f;
constexpr float kMaxPitch = 89.0f * 3.14159265f / 180.0f;

}  // namespace

OrbitCamera::OrbitCamera(const CameraBasis& initial, glm::vec3 worldUp, float pivotDistance)
    : initial_(initial),
      worldUp_(glm::normalize(worldUp)),
      distance_(std::max(pivotDistance, 1e-3f)) {
    const glm::vec3 f = initial.forward;
    pitch_ = std::asin(std::clamp(glm::dot(f, worldUp_), -1.0f, 1.0f));
    // UP is never parallel to VIEW (the parser rejects that), so the projection is not zero.
    horizontal_ = glm::normalize(f - glm::dot(f, worldUp_) * worldUp_);
    side_ = glm::cross(horizontal_, worldUp_);
    pivot_ = initial.eye + f * distance_;
}

glm::vec3 OrbitCamera::Forward() const {
    return std::cos(pitch_) * (std::cos(yaw_) * horizontal_ + std::sin(yaw_) * side_) +
           std::sin(pitch_) * worldUp_;
}

void OrbitCamera::Orbit(float dxPixels, float dyPixels) {
    if (dxPixels == 0.0f && dyPixels == 0.0f)
        return;
    // The scene follows the hand, as in most model viewers: dragging right turns it to the
    // right (the eye swings left around the pivot); dragging down tips its top towards the
    // viewer (the eye rises and looks down).
    yaw_ += dxPixels * kRadiansPerPixel;
    pitch_ = std::clamp(pitch_ - dyPixels * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
    moved_ = true;
}

void OrbitCamera::Pan(float dxPixels, float dyPixels, int imageHeight) {
    if ((dxPixels == 0.0f && dyPixels == 0.0f) || imageHeight <= 0)
        return;
    const CameraBasis b = Basis(false);
    // World units per pixel in the plane through the pivot.
    const float scale = 2.0f * distance_ * initial_.tanHalfY / float(imageHeight);
    pivot_ += (-dxPixels * b.right + dyPixels * b.up) * scale;
    moved_ = true;
}

void OrbitCamera::Zoom(float steps) {
    if (steps == 0.0f)
        return;
    distance_ = std::max(distance_ * std::pow(0.9f, steps), 1e-3f);
    moved_ = true;
}

CameraBasis OrbitCamera::Basis(bool dof) const {
    CameraBasis b = initial_;
    if (moved_) {
        b.forward = Forward();
        b.eye = pivot_ - b.forward * distance_;
        b.right = glm::normalize(glm::cross(b.forward, worldUp_));
        b.up = glm::cross(b.right, b.forward);
    }
    if (!dof) {
        b.focusDistance = 0.0f;
        b.lensRadius = 0.0f;
    } else if (initial_.lensRadius <= 0.0f) {
        b.focusDistance = distance_;
        b.lensRadius = 0.02f * distance_;
    }
    return b;
}

}  // namespace aperture::viewer
