#include "tracer/scene/emitter_checks.h"

#include <cmath>

#include "tracer/scene/tokenizer.h"

namespace aperture {

namespace {

// p (world) inside object o's unit shape at frame `frame`.
bool Inside(const Object& o, int frame, glm::vec3 p) {
    const glm::vec3 q =
        glm::vec3(glm::inverse(ObjectToWorld(o.FrameAt(frame))) * glm::vec4(p, 1.0f));
    return o.type == ShapeType::Cube
               ? std::fabs(q.x) < 0.5f && std::fabs(q.y) < 0.5f && std::fabs(q.z) < 0.5f
               : glm::dot(q, q) < 0.25f;
}

// Whether emitter e lies wholly inside closed shape o: the corners of its object-space
// bounding box (a sphere's too, which holds it) all inside o. Conservative for spheres.
bool Encloses(const Object& o, const Object& e, int frame) {
    const glm::mat4 m = ObjectToWorld(e.FrameAt(frame));
    for (int k = 0; k < 8; ++k) {
        const glm::vec4 c((k & 1) ? 0.5f : -0.5f, (k & 2) ? 0.5f : -0.5f, (k & 4) ? 0.5f : -0.5f,
                          1.0f);
        if (!Inside(o, frame, glm::vec3(m * c)))
            return false;
    }
    return true;
}

std::string At(const SourceLoc& loc, const std::string& message) {
    return FormatDiagnostic(loc.file, loc.line, loc.column, "warning", message);
}

}  // namespace

std::vector<std::string> BlackImageWarnings(const Scene& scene, int frame) {
    const CameraFrame& camera = scene.camera.frames.at(size_t(frame));
    std::vector<bool> worn(scene.materials.size(), false);
    std::vector<size_t> emitters;  // objects wearing an emitter of non-zero radiance
    bool anyWornEmitter = false;
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        const Material& m = scene.materials[scene.objects[k].material];
        worn[scene.objects[k].material] = true;
        anyWornEmitter = anyWornEmitter || m.IsEmitter();
        if (m.IsEmitter() && m.rgb != glm::vec3(0.0f))
            emitters.push_back(k);
    }
    const SourceLoc whole{scene.path, 1, 1};
    if (!anyWornEmitter) {
        std::string unworn;
        for (size_t i = 0; i < scene.materials.size(); ++i) {
            if (scene.materials[i].IsEmitter() && !worn[i])
                unworn += (unworn.empty() ? "MATERIAL " : ", ") + std::to_string(i);
        }
        return {At(whole, "no object wears an emitting material (EMITTANCE > 0)" +
                              (unworn.empty() ? std::string(" and none is defined")
                                              : "; " + unworn + " would emit") +
                              ": nothing lights the scene, the image is black")};
    }
    if (emitters.empty())
        return {At(
            whole,
            "every emitter worn has RGB 0 0 0 (radiance RGB * EMITTANCE = 0): the image is black")};
    // Rays start at the eye, or on the image plane with depth of field
    // (docs/guide/depth-of-field.md).
    const bool thinLens = camera.dof > 0.0f && camera.aperture > 0.0f;
    const glm::vec3 start = thinLens ? camera.eye + camera.view : camera.eye;
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        const Object& box = scene.objects[k];
        const Material& m = scene.materials[box.material];
        if (box.type == ShapeType::Mesh || m.IsEmitter() || m.refr > 0.0f ||
            Inside(box, frame, start))
            continue;
        bool all = true;
        for (size_t e : emitters) {
            const Object& emitter = scene.objects[e];
            all = all && emitter.type != ShapeType::Mesh && Encloses(box, emitter, frame);
        }
        if (all) {
            return {At(box.loc, "every emitter lies inside OBJECT " + std::to_string(k) +
                                    " (opaque " +
                                    (box.type == ShapeType::Cube ? "cube" : "sphere") +
                                    "), which the camera is outside of: no light reaches the "
                                    "camera, the image is black")};
        }
    }
    return {};
}

}  // namespace aperture
