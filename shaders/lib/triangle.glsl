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
    precise float T = u * (r.shear.z * a[r.k.z]) + v * (r.shear.z * b[r.k.z]) + w * (r.shear.z * c[r.k.z]);
    float s = det < 0.0 ? -1.0 : 1.0;
    if (T * s <= 0.0 || T * s >= tMax * abs(det)) return false;
    float invDet = 1.0 / det;
    t = T * invDet;
    bary = vec2(v, w) * invDet;
    return t < tMax;
}

// Uniform point on a triangle from [0,1)^2 (barycentrics of v1 and v2).
vec2 SampleTriangleBarycentrics(vec2 u) {
    float su = sqrt(u.x);
    return vec2(u.y * su, 1.0 - su);
}

#endif
