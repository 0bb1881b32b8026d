// Warps from the unit square and the local shading frame.
#ifndef APERTURE_SAMPLING_GLSL
#define APERTURE_SAMPLING_GLSL

const float kPi = 3.14159265358979323846;
const float kInvPi = 0.31830988618379067154;

// Shirley-Chiu concentric map of [0,1)^2 onto the unit disk (area-preserving).
vec2 SampleConcentricDisk(vec2 u) {
    vec2 o = 2.0 * u - 1.0;
    if (o.x == 0.0 && o.y == 0.0) return vec2(0.0);
    float r, theta;
    if (abs(o.x) > abs(o.y)) {
        r = o.x;
        theta = (kPi / 4.0) * (o.y / o.x);
    } else {
        r = o.y;
        theta = (kPi / 2.0) - (kPi / 4.0) * (o.x / o.y);
    }
    return r * vec2(cos(theta), sin(theta));
}

// Cosine-weighted hemisphere around +z; pdf = cos(theta) / pi.
vec3 SampleCosineHemisphere(vec2 u) {
    vec2 d = SampleConcentricDisk(u);
    return vec3(d, sqrt(max(0.0, 1.0 - dot(d, d))));
}

// Uniform direction on the unit sphere; pdf = 1 / (4 pi).
vec3 SampleUniformSphere(vec2 u) {
    float z = 1.0 - 2.0 * u.x;
    float r = sqrt(max(0.0, 1.0 - z * z));
    float phi = 2.0 * kPi * u.y;
    return vec3(r * cos(phi), r * sin(phi), z);
}

// Directions around +z with density proportional to cos^n; pdf = (n + 1) / (2 pi) cos^n.
vec3 SamplePhongLobe(vec2 u, float n) {
    float cosTheta = pow(1.0 - u.x, 1.0 / (n + 1.0));
    float sinTheta = sqrt(max(0.0, 1.0 - cosTheta * cosTheta));
    float phi = 2.0 * kPi * u.y;
    return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

// Orthonormal basis around a unit vector n (Duff et al. 2017): columns t, b, n.
mat3 FrameFromNormal(vec3 n) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float b = n.x * n.y * a;
    return mat3(vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x),
                vec3(b, s + n.y * n.y * a, -n.y), n);
}

float PowerHeuristic(float pdfA, float pdfB) {
    // pdfA^2 / (pdfA^2 + pdfB^2) through the ratio of the smaller pdf to the larger, which
    // cannot underflow: squared pdfs under 1e-19 are denormals, which GPUs flush to zero, and
    // the direct form then gave 0 / 0 (GlslWarps.PowerHeuristicValues on the H100).
    float r = min(pdfA, pdfB) / max(pdfA, pdfB);
    float r2 = r * r;
    float larger = 1.0 / (1.0 + r2);
    return pdfA >= pdfB ? larger : r2 * larger;
}

float Luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

#endif
