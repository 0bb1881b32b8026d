// Watertight ray/triangle intersection (Woop, Benthin and Wald, "Watertight Ray/Triangle
// Intersection", JCGT 2013) and uniform sampling of triangles. The ray is sheared so it runs
// along +z from the origin; each edge function then depends only on its edge's two projected
// vertices and flips sign exactly for the neighbour sharing the edge, so no ray passes between
// two triangles of a closed mesh. `precise` keeps the compiler from fusing the products into
// FMAs, which would break that exact antisymmetry. The paper's double-precision fallback for
// edge functions of exactly 0 is left out: with both sides accepted, a 0 means a hit on both
// neighbours, never a miss. Mirrored on the host by IntersectTriangle in tracer/scene/bvh.cpp.
#ifndef APERTURE_TRIANGLE_GLSL
#define APERTURE_TRIANGLE_GLSL

struct TriangleRay {
    vec3 origin;
    ivec3 k;    // kx, ky, kz: the dominant axis of the direction last
    vec3 shear; // Sx, Sy, Sz
};

TriangleRay MakeTriangleRay(vec3 o, vec3 d) {
    TriangleRay r;
    vec3 ad = abs(d);
    int kz = ad.x >= ad.y && ad.x >= ad.z ? 0 : (ad.y >= ad.z ? 1 : 2);
    int kx = kz == 2 ? 0 : kz + 1;
    int ky = kx == 2 ? 0 : kx + 1;
    if (d[kz] < 0.0) {  // keep the winding
        int tmp = kx;
        kx = ky;
        ky = tmp;
    }
    r.origin = o;
    r.k = ivec3(kx, ky, kz);
    r.shear = vec3(d[kx] / d[kz], d[ky] / d[kz], 1.0 / d[kz]);
    return r;
}

// pbrt's gamma(n) = n eps / (1 - n eps) (intersect.glsl's Gamma; this file stands alone).
float TriangleGamma(float n) {
    const float kEpsilon = 5.9604645e-8;  // half an ulp of 1
    return n * kEpsilon / (1.0 - n * kEpsilon);
}

// Both sides, t in (0, tMax). bary: weights of v1 and v2.
bool IntersectTriangle(TriangleRay r, vec3 v0, vec3 v1, vec3 v2, float tMax, out float t,
                       out vec2 bary) {
    precise vec3 a = v0 - r.origin;
    precise vec3 b = v1 - r.origin;
    precise vec3 c = v2 - r.origin;
    precise float ax = a[r.k.x] - r.shear.x * a[r.k.z];
    precise float ay = a[r.k.y] - r.shear.y * a[r.k.z];
    precise float bx = b[r.k.x] - r.shear.x * b[r.k.z];
    precise float by = b[r.k.y] - r.shear.y * b[r.k.z];
    precise float cx = c[r.k.x] - r.shear.x * c[r.k.z];
    precise float cy = c[r.k.y] - r.shear.y * c[r.k.z];
    precise float u = cx * by - cy * bx;
    precise float v = ax * cy - ay * cx;
    precise float w = bx * ay - by * ax;
    t = tMax;
    bary = vec2(0.0);
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
    precise float det = u + v + w;
    if (det == 0.0) return false;
    precise float az = r.shear.z * a[r.k.z];
    precise float bz = r.shear.z * b[r.k.z];
    precise float cz = r.shear.z * c[r.k.z];
    precise float T = u * az + v * bz + w * cz;
    float s = det < 0.0 ? -1.0 : 1.0;
    if (T * s <= 0.0 || T * s >= tMax * abs(det)) return false;
    float invDet = 1.0 / det;
    t = T * invDet;
    // pbrt-v4's conservative bound on the rounding error of t (PBR 4th ed., 6.8.7): a hit
    // nearer than it may lie behind the origin. On a 1e6:1 sliver det is as small as the
    // rounding of u, v, w, so T's sign is noise: without this test, rays spawned correctly
    // off a sliver and heading away hit it again at t ~ 1e-7 of its size
    // (validation/stress/reintersect_fuzz_test.cpp). The host mirror in bvh.cpp lacks it.
    float maxXt = max(max(abs(ax), abs(bx)), abs(cx));
    float maxYt = max(max(abs(ay), abs(by)), abs(cy));
    float maxZt = max(max(abs(az), abs(bz)), abs(cz));
    float maxE = max(max(abs(u), abs(v)), abs(w));
    float deltaX = TriangleGamma(5.0) * (maxXt + maxZt);
    float deltaY = TriangleGamma(5.0) * (maxYt + maxZt);
    float deltaZ = TriangleGamma(3.0) * maxZt;
    float deltaE = 2.0 * (TriangleGamma(2.0) * maxXt * maxYt + deltaY * maxXt + deltaX * maxYt);
    float deltaT = 3.0 * (TriangleGamma(3.0) * maxE * maxZt + deltaE * maxZt + deltaZ * maxE) * abs(invDet);
    if (t <= deltaT) return false;
    bary = vec2(v, w) * invDet;
    return t < tMax;
}

// Uniform point on a triangle from [0,1)^2 (barycentrics of v1 and v2).
vec2 SampleTriangleBarycentrics(vec2 u) {
    float su = sqrt(u.x);
    return vec2(u.y * su, 1.0 - su);
}

#endif
