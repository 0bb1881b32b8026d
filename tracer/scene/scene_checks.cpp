#include "tracer/scene/scene_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tracer/scene/tokenizer.h"

namespace aperture {

std::vector<std::string> EyeInsideObjectWarnings(const Scene& scene, int frame) {
    const CameraFrame& camera = scene.camera.frames.at(size_t(frame));
    // Primary rays start at the eye, or with depth of field on the image plane |VIEW| ahead
    // (docs/guide/depth-of-field.md): check the point they start from.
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

namespace {

// The surface an object's matrix makes of its unit shape, as numbers to compare: a sphere's
// is its centre and M M^T (the ellipsoid's quadric, blind to rotations that map it onto
// itself); a cube's or a mesh's is the whole matrix.
std::vector<float> SurfaceKey(const Object& object, const glm::mat4& m) {
    std::vector<float> key;
    if (object.type == ShapeType::Sphere) {
        const glm::mat3 l(m);
        const glm::mat3 q = l * glm::transpose(l);
        for (int c = 0; c < 3; ++c) {
            key.push_back(m[3][c]);
            for (int r = 0; r < 3; ++r)
                key.push_back(q[c][r]);
        }
    } else {
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 3; ++r)
                key.push_back(m[c][r]);
        }
    }
    return key;
}

}  // namespace

std::vector<std::string> CoincidentObjectWarnings(const Scene& scene, int frame) {
    (void)scene.camera.frames.at(size_t(frame));
    std::vector<std::vector<float>> keys;
    for (const Object& object : scene.objects)
        keys.push_back(SurfaceKey(object, ObjectToWorld(object.FrameAt(frame))));
    const char* names[] = {"cube", "sphere", "mesh"};
    std::vector<std::string> warnings;
    for (size_t j = 0; j < scene.objects.size(); ++j) {
        const Object& b = scene.objects[j];
        for (size_t i = 0; i < j; ++i) {
            const Object& a = scene.objects[i];
            if (a.type != b.type || (a.type == ShapeType::Mesh && a.meshPath != b.meshPath))
                continue;
            float scale = 0.0f, diff = 0.0f;
            for (size_t k = 0; k < keys[i].size(); ++k) {
                scale = std::max({scale, std::fabs(keys[i][k]), std::fabs(keys[j][k])});
                diff = std::max(diff, std::fabs(keys[i][k] - keys[j][k]));
            }
            if (diff > 1e-6f * scale)
                continue;
            warnings.push_back(FormatDiagnostic(
                b.loc.file, b.loc.line, b.loc.column, "warning",
                "OBJECT " + std::to_string(j) + " is the same " + names[int(b.type)] +
                    " as OBJECT " + std::to_string(i) + " in frame " + std::to_string(frame) +
                    " (same place, size and shape): which one a ray meets is the renderer's "
                    "tie-break, so renderers may disagree there"));
            break;
        }
    }
    return warnings;
}

}  // namespace aperture
