// Homogeneous media inside dielectric objects: Beer-Lambert absorption (ABSCOEFF) and, with
// SCATTER = 1, isotropic scattering (RSCTCOEFF). The host stores sigma_a in medium.rgb and
// sigma_s in medium.a (0 without scattering). RGB coefficients are handled by spectral MIS:
// the free-flight distance is sampled in one channel chosen uniformly, and weighted by the
// average of the three channels' densities (the one-sample balance heuristic).
#ifndef APERTURE_MEDIUM_GLSL
#define APERTURE_MEDIUM_GLSL

const uint kNoMedium = 0xffffffffu;

bool HasMedium(GpuMaterial m) { return any(greaterThan(m.medium, vec4(0.0))); }

// Travels tSurface through the medium. Returns true if a scattering event happens first, at
// distance tEvent; throughput takes the transmittance over the density of what happened.
bool SampleMedium(GpuMaterial m, float tSurface, vec2 u, inout vec3 throughput,
                  out float tEvent) {
    vec3 sigmaA = m.medium.rgb;
    float sigmaS = m.medium.a;
    tEvent = tSurface;
    if (sigmaS <= 0.0) {
        throughput *= exp(-sigmaA * tSurface);
        return false;
    }
    vec3 sigmaT = sigmaA + vec3(sigmaS);
    uint channel = min(uint(u.x * 3.0), 2u);
    float t = -log(1.0 - u.y) / sigmaT[channel];
    if (t < tSurface) {
        vec3 tr = exp(-sigmaT * t);
        float pdf = dot(sigmaT * tr, vec3(1.0 / 3.0));
        throughput *= sigmaS * tr / pdf;
        tEvent = t;
        return true;
    }
    vec3 tr = exp(-sigmaT * tSurface);
    throughput *= tr / dot(tr, vec3(1.0 / 3.0));
    return false;
}

#endif
