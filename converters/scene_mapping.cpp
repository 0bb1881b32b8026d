#include "converters/scene_mapping.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "tracer/model/material.h"

namespace aperture {

MappedCamera MapCamera(const Scene& scene, const ConvertOptions& o) {
    const int frames = int(scene.camera.frames.size());
    if (o.frame < 0 || o.frame >= frames) {
        throw std::runtime_error("--frame " + std::to_string(o.frame) +
                                 " is out of range: " + scene.path + " has " +
                                 std::to_string(frames) + " camera frame(s)");
    }
    MappedCamera c;
    c.width = o.width.value_or(scene.camera.width);
    c.height = o.height.value_or(scene.camera.height);
    c.spp = o.spp.value_or(scene.camera.iterations);
    c.basis = ComputeCameraBasis(scene.camera, o.frame, c.width, c.height);
    if (c.basis.lensRadius > 0.0f) {
        // The tracer's lens is a disk of radius r in the image plane at |VIEW|, its rays all
        // pass through the focus at DOF: a blur cone with apex at DOF and base r at |VIEW|.
        // A thin lens at the eye of radius r * DOF / (DOF - |VIEW|) has the same cone on the
        // axis. The focal sphere becomes the focal plane (equal on the axis).
        c.thinLens = true;
        c.focusDistance = c.basis.focusDistance;
        const float gap = c.basis.focusDistance - c.basis.viewLength;
        c.lensRadius =
            gap > 0.0f ? c.basis.lensRadius * c.basis.focusDistance / gap : c.basis.lensRadius;
    }
    return c;
}

MappedMaterial MapMaterial(const Material& m) {
    // The tracer's own folding (probabilities, energy-scaled albedos): one source of truth.
    const gpu::GpuMaterial g = ResolveMaterial(m);
    MappedMaterial r;
    r.emitter = m.IsEmitter();
    r.emission = glm::vec3(g.emission);
    r.pMirror = g.diffuse.a;
    r.pGlass = std::max(0.0f, g.specular.a - g.diffuse.a);
    r.pRemainder = std::max(0.0f, 1.0f - g.specular.a);
    r.mirrorTint = glm::vec3(g.specular);
    r.ior = m.ior > 0.0f ? m.ior : 1.0f;
    r.diffuse = glm::vec3(g.diffuse);
    r.phong = glm::vec3(g.phong);
    r.phongExponent = g.phong.a;
    r.pPhong = g.lobe.x;
    // As the tracer's medium (shaders/lib/medium.glsl): sigma_a always, sigma_s with SCATTER.
    r.sigmaA = m.absCoeff;
    r.sigmaS = m.scatter > 0.0f ? m.rsctCoeff : 0.0f;
    return r;
}

std::string Where(const SourceLoc& loc) {
    return loc.file + ":" + std::to_string(loc.line);
}

std::string Num(double v) {
    if (v == 0.0)
        return "0";  // also turns -0 into 0
    char buf[32];
    for (int precision = 6; precision <= 9; ++precision) {
        std::snprintf(buf, sizeof buf, "%.*g", precision, v);
        if (float(std::strtod(buf, nullptr)) == float(v))
            break;
    }
    return buf;
}

void NoteList::Add(const std::string& note) {
    if (std::find(notes_.begin(), notes_.end(), note) == notes_.end())
        notes_.push_back(note);
}

}  // namespace aperture
