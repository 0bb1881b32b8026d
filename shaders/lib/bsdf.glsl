// The format's materials as a mixture chosen per scattering event: mirror with P(mirror),
// Fresnel dielectric with P(dielectric), otherwise the "remainder": Lambertian diffuse plus,
// when SPECEX > 0, a normalised Phong lobe. The host folds the format's values into
// GpuMaterial (probabilities, energy-conserving albedos), see tracer/render/gpu_scene.cpp.
#ifndef APERTURE_BSDF_GLSL
#define APERTURE_BSDF_GLSL

#include "lib/features.glsl"  // APERTURE_HAS_PHONG: kHasPhong, true unless the host says
#include "lib/sampling.glsl"

// Unpolarised Fresnel reflectance of a smooth dielectric; eta = n_transmitted / n_incident,
// cosI in [0, 1]. Returns 1 under total internal reflection.
float FresnelDielectric(float cosI, float eta) {
    float sin2T = (1.0 - cosI * cosI) / (eta * eta);
    if (sin2T >= 1.0) return 1.0;
    float cosT = sqrt(1.0 - sin2T);
    float rPar = (eta * cosI - cosT) / (eta * cosI + cosT);
    float rPerp = (cosI - eta * cosT) / (cosI + eta * cosT);
    return 0.5 * (rPar * rPar + rPerp * rPerp);
}

// Remainder lobe; n is the shading normal on the side of wo, all vectors unit length.
vec3 EvalRemainder(GpuMaterial m, vec3 n, vec3 wo, vec3 wi) {
    if (dot(n, wi) <= 0.0) return vec3(0.0);
    vec3 f = m.diffuse.rgb * kInvPi;
    float e = PhongExponent(m);
    if (APERTURE_HAS_PHONG && e > 0.0) {
        float c = max(0.0, dot(reflect(-wo, n), wi));
        f += m.phong.rgb * ((e + 2.0) / (2.0 * kPi)) * pow(c, e);
    }
    return f;
}

float PdfRemainder(GpuMaterial m, vec3 n, vec3 wo, vec3 wi) {
    float cosI = dot(n, wi);
    if (cosI <= 0.0) return 0.0;
    float pPhong = PhongLobeProbability(m);
    float pdf = (1.0 - pPhong) * cosI * kInvPi;
    if (APERTURE_HAS_PHONG && pPhong > 0.0) {
        float e = PhongExponent(m);
        float c = max(0.0, dot(reflect(-wo, n), wi));
        pdf += pPhong * ((e + 1.0) / (2.0 * kPi)) * pow(c, e);
    }
    return pdf;
}

// Picks the Phong lobe with probability PhongLobeProbability, else the cosine lobe. False when the sampled
// direction falls below the surface (the sample then carries no energy).
bool SampleRemainder(GpuMaterial m, vec3 n, vec3 wo, vec3 u, out vec3 wi) {
    if (APERTURE_HAS_PHONG && u.x < PhongLobeProbability(m)) {
        wi = FrameFromNormal(reflect(-wo, n)) * SamplePhongLobe(u.yz, PhongExponent(m));
    } else {
        wi = FrameFromNormal(n) * SampleCosineHemisphere(u.yz);
    }
    return dot(wi, n) > 0.0;
}

#endif
