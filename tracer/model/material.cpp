#include "tracer/model/material.h"

#include <algorithm>

namespace aperture {

gpu::GpuMaterial ResolveMaterial(const Material& m) {
    glm::vec3 kd = m.rgb;
    glm::vec3 ks = m.specExponent > 0.0f ? m.specRgb : glm::vec3(0.0f);
    // Energy conservation: diffuse plus Phong albedo may not exceed 1 in any channel.
    const glm::vec3 total = kd + ks;
    const float peak = std::max(total.r, std::max(total.g, total.b));
    if (peak > 1.0f) {
        kd /= peak;
        ks /= peak;
    }
    const float lumD = Luminance(kd), lumS = Luminance(ks);
    const float pPhong = lumS > 0.0f ? lumS / (lumD + lumS) : 0.0f;
    gpu::GpuMaterial g{};
    g.diffuse = glm::vec4(kd, m.refl);
    g.specular = glm::vec4(m.specRgb, m.refl + m.refr);
    g.phong = glm::vec4(ks, ks == glm::vec3(0.0f) ? 0.0f : m.specExponent);
    g.emission = glm::vec4(m.rgb * m.emittance, m.ior);
    g.lobe = glm::vec4(pPhong, 0.0f, 0.0f, 0.0f);
    g.medium = glm::vec4(m.absCoeff, m.scatter > 0.0f ? m.rsctCoeff : 0.0f);
    return g;
}

}  // namespace aperture
