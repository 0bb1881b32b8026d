// Mouse camera of the viewer: orbit about a pivot, pan in the pivot's plane, zoom towards it,
// starting from one camera keyframe of the scene and keeping its field of view and lens.
#pragma once

#include <glm/glm.hpp>

#include "tracer/scene/camera.h"

namespace aperture::viewer {

class OrbitCamera {
public:
    /// `worldUp` is the keyframe's UP (the orbit's vertical axis); `pivotDistance` > 0 puts
    /// the pivot that far along the view direction.
    OrbitCamera(const CameraBasis& initial, glm::vec3 worldUp, float pivotDistance);

    /// Mouse drag in pixels, the scene following the hand: 0.25 degrees per pixel; the
    /// elevation stays within +-89 degrees.
    void Orbit(float dxPixels, float dyPixels);
    /// Moves eye and pivot so the pivot's plane follows the cursor of an image `imageHeight`
    /// pixels tall.
    void Pan(float dxPixels, float dyPixels, int imageHeight);
    /// Scroll steps: each step brings the eye 10% closer to the pivot (negative: away).
    void Zoom(float steps);

    /// The basis to render. While nothing moved it is exactly the keyframe's basis, so the
    /// viewer's image matches `aperture render` of that frame. With `dof` and a keyframe
    /// without a lens, a thin lens focused on the pivot (radius 2% of its distance).
    CameraBasis Basis(bool dof) const;

    bool Moved() const { return moved_; }
    float PivotDistance() const { return distance_; }
    glm::vec3 Pivot() const { return pivot_; }

private:
    glm::vec3 Forward() const;

    CameraBasis initial_;
    glm::vec3 worldUp_;
    glm::vec3 horizontal_;  // the initial view direction projected off worldUp
    glm::vec3 side_;        // cross(horizontal_, worldUp_)
    glm::vec3 pivot_;
    float distance_;
    float yaw_ = 0.0f;    // radians about worldUp_, from horizontal_
    float pitch_ = 0.0f;  // radians of elevation
    bool moved_ = false;
};

}  // namespace aperture::viewer
