#include "tracer/scene/scene_checks.h"

#include <cmath>
#include <cstdio>

#include "tracer/scene/tokenizer.h"

namespace aperture {

std::vector<std::string> EyeInsideObjectWarnings(const Scene& scene, int frame) {
    const CameraFrame& camera = scene.camera.frames.at(size_t(frame));
    // Primary rays start at the eye, or with depth of field on the image plane |VIEW| ahead
    // (DESIGN.md): check the point they start from.
    const bool thinLens = camera.dof > 0.0f && camera.aperture > 0.0f;
    const glm::vec3 eye = thinLens ? camera.eye + camera.view : camera.eye;
    std::vector<std::string> warnings;
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        const Object& object = scene.objects[k];
        if (object.type == ShapeType::Mesh)
            continue;
        // In object space the shapes are the unit ones: cube [-0.5, 0.5]^3, sphere radius 0.5.
        const glm::mat4 worldToObject = glm::inverse(ObjectToWorld(object.FrameAt(frame)));
        const glm::vec3 p = glm::vec3(worldToObject * glm::vec4(eye, 1.0f));
        const bool inside =
            object.type == ShapeType::Cube
                ? std::fabs(p.x) < 0.5f && std::fabs(p.y) < 0.5f && std::fabs(p.z) < 0.5f
                : glm::length(p) < 0.5f;
        if (!inside)
            continue;
        char eyeText[96];
        std::snprintf(eyeText, sizeof eyeText, "(%g, %g, %g)", eye.x, eye.y, eye.z);
        warnings.push_back(FormatDiagnostic(
            object.loc.file, object.loc.line, object.loc.column, "warning",
            std::string(thinLens ? "the image-plane centre " : "the camera eye ") + eyeText +
                " of frame " + std::to_string(frame) + " is inside OBJECT " + std::to_string(k) +
                " (" + (object.type == ShapeType::Cube ? "cube" : "sphere") +
                "); every primary ray starts inside it"));
    }
    return warnings;
}

}  // namespace aperture
