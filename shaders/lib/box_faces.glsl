// The faces of box emitters as solid-angle light sampling sees them: each face's spherical
// rectangle (Urena, Fajardo and King 2013, "An Area-Preserving Parametrization for Spherical
// Rectangles", section 3), the faces a point outside sees and their choice weights.
// Where one reciprocal square root gives a quotient, it replaces a square root and a division
// (fewer special-function operations; the NVIDIA H100 ran no faster for it, nor slower). What
// made solid-angle sampling 13% faster there is the world boxes' form below
// (bench/results/h100_2026-12-25_world_faces).
// Requires what lib/emitters.glsl requires.
#ifndef APERTURE_BOX_FACES_GLSL
#define APERTURE_BOX_FACES_GLSL

#include "lib/emitters.glsl"  // VisibleFaceAreas
#include "lib/intersect.glsl"

// Below this (steradians) a face's spherical rectangle is sampled by area: the rectangle's
// solid angle is a difference of angles near 2 pi, whose float error would then dominate.
const float kMinRectangleSolidAngle = 1e-3;
const float kTwoPi = 6.28318530717958647692;

// v[axis] and the unit vector along axis, by selects: a vector indexed by a value that differs
// between lanes may be kept in local memory instead of registers.
float AxisComponent(vec3 v, uint axis) { return axis == 0u ? v.x : (axis == 1u ? v.y : v.z); }
vec3 AxisVector(uint axis) { return vec3(axis == 0u ? 1.0 : 0.0, axis == 1u ? 1.0 : 0.0, axis == 2u ? 1.0 : 0.0); }

// ---- Spherical rectangles.

struct SphericalRectangle {
    vec3 o, x, y, z;  // the reference point and the rectangle's local frame (z away from it)
    float x0, x1, y0, y1, z0;
    float b0, b1, solidAngle;
    vec2 startAngle;  // (cos k, sin k) of the paper's k = 2 pi - g2 - g3
};

// The angle of v in (-pi, pi], with the relative precision of v near 0: a reflection and
// rotations by pi/2, pi/4 and pi/8 bring it below pi/8, where an odd polynomial of degree 9
// (fitted to atan's relative error, 1.2e-7 at worst in float) gives it. Cheaper than GLSL's
// atan on lavapipe, and the same arithmetic on every device.
float AngleOf(vec2 v) {
    bool below = v.y < 0.0;
    v.y = abs(v.y);
    float angle = 0.0;
    if (v.x < 0.0) {
        v = vec2(v.y, -v.x);
        angle = 0.5 * kPi;
    }
    if (v.y > v.x) {
        v = vec2(v.x + v.y, v.y - v.x);
        angle += 0.25 * kPi;
    }
    const float kTanEighthPi = 0.41421356, kCosEighthPi = 0.92387953, kSinEighthPi = 0.38268343;
    if (v.y > kTanEighthPi * v.x) {
        v = vec2(kCosEighthPi * v.x + kSinEighthPi * v.y, kCosEighthPi * v.y - kSinEighthPi * v.x);
        angle += 0.125 * kPi;
    }
    float t = v.y / v.x, t2 = t * t;
    angle += t * (1.0 + t2 * (-0.333328992 + t2 * (0.199777827 + t2 * (-0.138867497 + t2 * 0.0809815824))));
    return below ? -angle : angle;
}

vec2 ComplexProduct(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }

void FinishSphericalRectangle(inout SphericalRectangle r);

// The rectangle corner + a ex + b ey (a, b in [0, 1]; ex, ey orthogonal) seen from o.
SphericalRectangle MakeSphericalRectangle(vec3 corner, vec3 ex, vec3 ey, vec3 o) {
    SphericalRectangle r;
    r.o = o;
    float exl = length(ex), eyl = length(ey);
    r.x = ex / exl;
    r.y = ey / eyl;
    r.z = cross(r.x, r.y);
    vec3 d = corner - o;
    r.z0 = dot(d, r.z);
    if (r.z0 > 0.0) {
        r.z = -r.z;
        r.z0 = -r.z0;
    }
    r.x0 = dot(d, r.x);
    r.y0 = dot(d, r.y);
    r.x1 = r.x0 + exl;
    r.y1 = r.y0 + eyl;
    FinishSphericalRectangle(r);
    return r;
}

// The solid angle and the sampler's constants of r, whose frame and bounds are set.
void FinishSphericalRectangle(inout SphericalRectangle r) {
    // The solid angle of [x0, x1] x [y0, y1] at height h = -z0 is the signed sum over the
    // corners of atan(x y / (h l)), l the corner's distance; each term is the angle of the
    // complex number (h l, x y), so the sum is the angle of their product (the negative terms
    // conjugated): four square roots and one angle, where the paper's four plane normals and
    // four acos were 13% of an NVIDIA H100's time with --light-sampling solid-angle
    // (bench/results/h100_2026-12-25_sampler_cost); and more precise in float: 1.7e-4 relative
    // error at worst above kMinRectangleSolidAngle on lavapipe, the acos form 2e-3 in a float32
    // emulation (GlslLightSampling.RectangleSolidAngleIsTheExactOneInFloat). The terms are
    // products of up to eight coordinates, so they are taken in units of the largest one.
    float unit = 1.0 / max(max(max(abs(r.x0), abs(r.x1)), max(abs(r.y0), abs(r.y1))), -r.z0);
    float x0 = r.x0 * unit, x1 = r.x1 * unit, y0 = r.y0 * unit, y1 = r.y1 * unit, h = -r.z0 * unit;
    float h2 = h * h;
    vec2 c00 = vec2(h * sqrt(x0 * x0 + y0 * y0 + h2), x0 * y0), c01 = vec2(h * sqrt(x0 * x0 + y1 * y1 + h2), x0 * y1);
    vec2 c10 = vec2(h * sqrt(x1 * x1 + y0 * y0 + h2), x1 * y0), c11 = vec2(h * sqrt(x1 * x1 + y1 * y1 + h2), x1 * y1);
    vec2 minus = ComplexProduct(c01, c10);
    float angle = AngleOf(ComplexProduct(ComplexProduct(c11, c00), vec2(minus.x, -minus.y)));
    // In (0, 2 pi): an angle below -kMinRectangleSolidAngle is past pi. Just below 0 it is either
    // a tiny solid angle rounded or the point all but on the face; either is sampled by area.
    r.solidAngle = h > 0.0 ? (angle < -kMinRectangleSolidAngle ? angle + kTwoPi : angle) : 0.0;
    // The sampler's k = 2 pi - g2 - g3, by its cosine and sine: g2 and g3, the interior angles
    // at corners (x0, y1) and (x0, y0) between the planes through o and the edges, have
    // (cos, sin) proportional to (x0 y1, h l01) and (-x0 y0, h l00); k is the angle of the
    // conjugate of their product.
    vec2 g23 = ComplexProduct(vec2(c01.y, c01.x), vec2(-c00.y, c00.x));
    r.startAngle = vec2(g23.x, -g23.y) * inversesqrt(dot(g23, g23));
    r.b0 = -y0 * inversesqrt(y0 * y0 + h2);  // n0.z: n0 = (0, z0, -y0) / its length
    r.b1 = y1 * inversesqrt(y1 * y1 + h2);   // n2.z: n2 = (0, -z0, y1) / its length
}

vec3 SampleSphericalRectangle(SphericalRectangle r, vec2 u) {
    // au = u solidAngle + k, by the angle-sum formulas from k's cosine and sine.
    float phi = u.x * r.solidAngle;
    float cosPhi = cos(phi), sinPhi = sin(phi);
    float cosAu = cosPhi * r.startAngle.x - sinPhi * r.startAngle.y;
    float sinAu = sinPhi * r.startAngle.x + cosPhi * r.startAngle.y;
    float fu = (cosAu * r.b0 - r.b1) / sinAu;
    float cu = clamp((fu > 0.0 ? 1.0 : -1.0) * inversesqrt(fu * fu + r.b0 * r.b0), -1.0, 1.0);
    float xu = clamp(-(cu * r.z0) * inversesqrt(max(1.0 - cu * cu, 1e-14)), r.x0, r.x1);
    float d2 = xu * xu + r.z0 * r.z0;  // the squared distance to the point's line x = xu
    float h0 = r.y0 * inversesqrt(d2 + r.y0 * r.y0), h1 = r.y1 * inversesqrt(d2 + r.y1 * r.y1);
    float hv = h0 + u.y * (h1 - h0), hv2 = hv * hv;
    float yv = hv2 < 1.0 - 1e-6 ? hv * d2 * inversesqrt(d2 * (1.0 - hv2)) : r.y1;  // hv d / sqrt(1 - hv^2)
    return r.o + xu * r.x + yv * r.y + r.z0 * r.z;
}

// Face f of the canonical cube (axis f >> 1, side (f & 1) ? +0.5 : -0.5) in world space.
SphericalRectangle CubeFaceRectangle(GpuShape s, uint f, vec3 ref) {
    uint axis = f >> 1u;
    vec3 e0 = ((f & 1u) == 1u ? 0.5 : -0.5) * AxisVector(axis);
    vec3 e1 = AxisVector((axis + 1u) % 3u), e2 = AxisVector((axis + 2u) % 3u);
    vec3 corner = ToWorldPoint(s, e0 - 0.5 * e1 - 0.5 * e2);
    return MakeSphericalRectangle(corner, ToWorldVector(s, e1), ToWorldVector(s, e2), ref);
}

// Centre of face f of the canonical cube; twice it is the face's object normal.
vec3 CubeFaceCentre(uint f) {
    vec3 c = vec3(0.0);
    c[f >> 1u] = (f & 1u) == 1u ? 0.5 : -0.5;
    return c;
}

// The face of the canonical cube that object-space point pObj (on its surface) lies on.
uint CubeFaceOf(vec3 pObj) {
    vec3 q = abs(pObj);
    uint axis = q.x >= q.y && q.x >= q.z ? 0u : (q.y >= q.z ? 1u : 2u);
    return 2u * axis + (AxisComponent(pObj, axis) > 0.0 ? 1u : 0u);
}

// A face's choice weight: its projected solid angle A |n . (c - ref)| / d^3 from ref (world
// area A, alongNormal = n . (c - ref), toFace = c - ref of length d), clamped to [1e-30, 2 pi].
float FaceChoiceWeight(float area, float alongNormal, vec3 toFace) {
    float inverseDistance = inversesqrt(dot(toFace, toFace));
    return clamp(area * abs(alongNormal) * (inverseDistance * inverseDistance * inverseDistance), 1e-30, kTwoPi);
}

// Choice weights of the faces a point outside the box sees (FaceChoiceWeight); 0 for the faces
// it does not see, whose world areas `area` are 0 too.
// Cheap (no spherical rectangle) and positive for every face ref is outside of, which is
// all unbiasedness needs. Returns their sum.
float CubeFaceWeights(GpuEmitter em, GpuShape s, vec3 ref, out float weight[6], out float area[6]) {
    VisibleFaceAreas(em, ToObjectPoint(s, ref), area);
    float sum = 0.0;
    for (uint f = 0u; f < 6u; ++f) {
        weight[f] = 0.0;
        if (area[f] <= 0.0) continue;
        vec3 c = CubeFaceCentre(f);
        vec3 toFace = ToWorldPoint(s, c) - ref;
        vec3 n = normalize(ToWorldNormal(s, 2.0 * c));
        weight[f] = FaceChoiceWeight(area[f], dot(n, toFace), toFace);
        sum += weight[f];
    }
    return sum;
}

bool InsideCube(GpuShape s, vec3 ref) { return all(lessThanEqual(abs(ToObjectPoint(s, ref)), vec3(0.5))); }

// ---- World boxes: an axis-aligned box thick against the float spacing of its position (the
// slab test's, GpuShape.worldLo.w = 1) by its world bounds and its world faces, 2 * axis + side
// (side 1: the upper bound). Their rectangles' frames are the world's axes, so no transform
// and no normalisation is left, and a sampled point lies on its face's plane exactly.

bool IsWorldBox(GpuShape s) { return s.info.x == kShapeCube && s.worldLo.w != 0.0; }

// CubeFaceWeights' weights and areas for the world faces of [lo, hi].
float WorldBoxFaceWeights(vec3 lo, vec3 hi, vec3 ref, out float weight[6], out float area[6]) {
    vec3 extent = hi - lo, centre = 0.5 * (lo + hi);
    vec3 faceArea = vec3(extent.y * extent.z, extent.z * extent.x, extent.x * extent.y);
    float sum = 0.0;
    for (uint a = 0u; a < 3u; ++a) {
        bool below = ref[a] < lo[a], above = ref[a] > hi[a];
        vec3 toFace = centre - ref;
        toFace[a] = (above ? hi[a] : lo[a]) - ref[a];
        float w = below || above ? FaceChoiceWeight(faceArea[a], toFace[a], toFace) : 0.0;
        weight[2u * a] = below ? w : 0.0;
        weight[2u * a + 1u] = above ? w : 0.0;
        area[2u * a] = below ? faceArea[a] : 0.0;
        area[2u * a + 1u] = above ? faceArea[a] : 0.0;
        sum += w;
    }
    return sum;
}

// World face `face` of [lo, hi] seen from ref: MakeSphericalRectangle's rectangle, with the
// face's two other axes (in cyclic order, so that x cross y is the face's axis) as x and y.
SphericalRectangle WorldBoxFaceRectangle(vec3 lo, vec3 hi, uint face, vec3 ref) {
    uint a = face >> 1u, b = (a + 1u) % 3u, c = (a + 2u) % 3u;
    vec3 toLo = lo - ref, toHi = hi - ref;
    float toPlane = AxisComponent((face & 1u) == 1u ? toHi : toLo, a);
    SphericalRectangle r;
    r.o = ref;
    r.x = AxisVector(b);
    r.y = AxisVector(c);
    r.z = (toPlane > 0.0 ? -1.0 : 1.0) * AxisVector(a);  // away from ref
    r.z0 = -abs(toPlane);
    r.x0 = AxisComponent(toLo, b);
    r.x1 = AxisComponent(toHi, b);
    r.y0 = AxisComponent(toLo, c);
    r.y1 = AxisComponent(toHi, c);
    FinishSphericalRectangle(r);
    return r;
}

// The world face of [lo, hi] that world point p (on its surface) lies on.
uint WorldBoxFaceOf(vec3 lo, vec3 hi, vec3 p) {
    vec3 q = abs(2.0 * p - (lo + hi)) / (hi - lo);  // 1 on the faces
    uint axis = q.x >= q.y && q.x >= q.z ? 0u : (q.y >= q.z ? 1u : 2u);
    return 2u * axis + (2.0 * AxisComponent(p, axis) > AxisComponent(lo + hi, axis) ? 1u : 0u);
}

// ---- What solid-angle sampling asks of a box emitter: a world box by its world faces,
// another by the canonical cube's (object) faces. An emitter is always the one or the other,
// so its light samples, its MIS densities and the density they reuse name the same faces.

bool OutsideBox(GpuShape s, vec3 ref) {
    if (IsWorldBox(s)) return any(lessThan(ref, s.worldLo.xyz)) || any(greaterThan(ref, s.worldHi.xyz));
    return !InsideCube(s, ref);
}

float BoxFaceWeights(GpuEmitter em, GpuShape s, vec3 ref, out float weight[6], out float area[6]) {
    if (IsWorldBox(s)) return WorldBoxFaceWeights(s.worldLo.xyz, s.worldHi.xyz, ref, weight, area);
    return CubeFaceWeights(em, s, ref, weight, area);
}

SphericalRectangle BoxFaceRectangle(GpuShape s, uint face, vec3 ref) {
    if (IsWorldBox(s)) return WorldBoxFaceRectangle(s.worldLo.xyz, s.worldHi.xyz, face, ref);
    return CubeFaceRectangle(s, face, ref);
}

// The unit outward normal of the face, in the world.
vec3 BoxFaceNormal(GpuShape s, uint face) {
    if (IsWorldBox(s)) {
        return ((face & 1u) == 1u ? 1.0 : -1.0) * AxisVector(face >> 1u);
    }
    return normalize(ToWorldNormal(s, 2.0 * CubeFaceCentre(face)));
}

// The face that a point on the box lies on (world point p, object point pObj).
uint BoxFaceOf(GpuShape s, vec3 p, vec3 pObj) {
    return IsWorldBox(s) ? WorldBoxFaceOf(s.worldLo.xyz, s.worldHi.xyz, p) : CubeFaceOf(pObj);
}

#endif
