// What both converters share: the tracer's camera and material semantics reduced to the
// quantities a reference renderer takes (thin-lens camera, linear lobe mixture, emitters),
// and the notes about what has no exact counterpart. The numbers come from the tracer's own
// code (ComputeCameraBasis, ResolveMaterial), so the converters follow it when it changes.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "converters/convert_options.h"
#include "tracer/scene/camera.h"
#include "tracer/scene/scene.h"

namespace aperture {

/// The pinhole camera of one frame at the output resolution, plus its thin-lens equivalent.
struct MappedCamera {
    CameraBasis basis;  // eye, forward, right = cross(forward, up), up, tanHalfX/Y
    int width = 0, height = 0;
    int64_t spp = 0;
    bool thinLens = false;
    float focusDistance = 0.0f;  // DOF, measured along the view axis (focal plane)
    float lensRadius = 0.0f;     // at the eye, chosen so on-axis blur circles match the tracer's
};

/// The format's material as the tracer renders it: a linear mixture of a tinted mirror
/// (weight pMirror), a smooth dielectric (pGlass) and the remainder (diffuse + Phong).
struct MappedMaterial {
    bool emitter = false;
    glm::vec3 emission{0.0f};  // radiance RGB * EMITTANCE
    float pMirror = 0.0f, pGlass = 0.0f, pRemainder = 1.0f;
    glm::vec3 mirrorTint{0.0f};  // SPECRGB
    float ior = 1.0f;
    glm::vec3 diffuse{0.0f};     // remainder's Lambertian albedo, after energy scaling
    glm::vec3 phong{0.0f};       // remainder's Phong albedo, after energy scaling
    float phongExponent = 0.0f;  // 0 = no Phong lobe
    float pPhong = 0.0f;         // the tracer's lobe choice inside the remainder
    glm::vec3 sigmaA{0.0f};      // interior medium (entered by refraction), per world unit
    float sigmaS = 0.0f;         // isotropic scattering, SCATTER = 1 only
    bool HasMedium() const { return pGlass > 0.0f && (sigmaS > 0.0f || sigmaA != glm::vec3(0.0f)); }
};

/// Throws std::runtime_error for a frame out of range.
MappedCamera MapCamera(const Scene& scene, const ConvertOptions& options);

MappedMaterial MapMaterial(const Material& material);

/// "FILE:LINE" of a scene element, for comments in the output.
std::string Where(const SourceLoc& loc);

/// Shortest text that reads back as the same float.
std::string Num(double v);

/// Collects the approximations a converted file needs, once each, for its header comment.
class NoteList {
public:
    void Add(const std::string& note);
    const std::vector<std::string>& Notes() const { return notes_; }

private:
    std::vector<std::string> notes_;
};

}  // namespace aperture
