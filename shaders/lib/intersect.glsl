// Ray intersection with the format's analytic shapes, in object space: the world ray is
// mapped by the shape's inverse affine transform without renormalising, so t stays a world
// distance. Requires a `shapes` buffer of GpuShape declared by the including shader.
#ifndef APERTURE_INTERSECT_GLSL
#define APERTURE_INTERSECT_GLSL

// Shape i as the traversal and light sampling see it: the frame's record, unless
// lib/motion.glsl (included first) supplies the shape at the sample's shutter time.
#ifndef APERTURE_SCENE_SHAPE
#define APERTURE_SCENE_SHAPE
GpuShape SceneShape(uint i) { return shapes[i]; }
#endif

vec3 ToObjectPoint(GpuShape s, vec3 p) {
    vec4 h = vec4(p, 1.0);
    return vec3(dot(s.toObject[0], h), dot(s.toObject[1], h), dot(s.toObject[2], h));
}
vec3 ToObjectVector(GpuShape s, vec3 v) {
    return vec3(dot(s.toObject[0].xyz, v), dot(s.toObject[1].xyz, v), dot(s.toObject[2].xyz, v));
}
vec3 ToWorldPoint(GpuShape s, vec3 p) {
    vec4 h = vec4(p, 1.0);
    return vec3(dot(s.toWorld[0], h), dot(s.toWorld[1], h), dot(s.toWorld[2], h));
}
vec3 ToWorldVector(GpuShape s, vec3 v) {
    return vec3(dot(s.toWorld[0].xyz, v), dot(s.toWorld[1].xyz, v), dot(s.toWorld[2].xyz, v));
}
// Normals map by the inverse transpose: transpose(toObject) * n.
vec3 ToWorldNormal(GpuShape s, vec3 n) {
    return n.x * s.toObject[0].xyz + n.y * s.toObject[1].xyz + n.z * s.toObject[2].xyz;
}

// The ray's reciprocal direction for slab tests, computed once per ray and shared by every
// box it meets. Axis-parallel rays: a zero component would give 0 * inf = NaN for an origin on
// a slab plane; a tiny one gives huge but ordered slab distances instead.
vec3 SlabReciprocal(vec3 d) {
    const float kTiny = 1e-30;
    vec3 tinySigned = mix(vec3(kTiny), vec3(-kTiny), lessThan(d, vec3(0.0)));
    return 1.0 / mix(d, tinySigned, lessThan(abs(d), vec3(kTiny)));
}

// Nearest t in (tMin, tMax) of the box [lo, hi] for the ray o + t d with inv =
// SlabReciprocal(d), or tMax when missed.
float IntersectSlabs(vec3 lo, vec3 hi, vec3 o, vec3 inv, float tMin, float tMax) {
    vec3 t0 = (lo - o) * inv;
    vec3 t1 = (hi - o) * inv;
    vec3 tNear = min(t0, t1);
    vec3 tFar = max(t0, t1);
    float enter = max(max(tNear.x, tNear.y), tNear.z);
    float exit = min(min(tFar.x, tFar.y), tFar.z);
    if (enter > exit) return tMax;
    if (enter > tMin && enter < tMax) return enter;
    if (exit > tMin && exit < tMax) return exit;
    return tMax;
}

// Whether the ray o + t d, t in (0, tMax), may meet the slab [lo, hi] of one axis (o, inv that
// axis's origin and SlabReciprocal component): false only where IntersectSlabs of a box with
// this slab misses, by the same products, so a shadow test that skips the box on false keeps its
// bits. A wall's thin axis is the one to ask: a segment between two points of a room never
// crosses it, and the answer costs two products instead of six.
bool SlabAxisMayMeet(float lo, float hi, float o, float inv, float tMax) {
    float t0 = (lo - o) * inv;
    float t1 = (hi - o) * inv;
    return max(t0, t1) > 0.0 && min(t0, t1) < tMax;
}

// Nearest t in (tMin, tMax) of the cube [-0.5, 0.5]^3, or tMax when missed.
float IntersectCube(vec3 o, vec3 d, float tMin, float tMax) {
    return IntersectSlabs(vec3(-0.5), vec3(0.5), o, SlabReciprocal(d), tMin, tMax);
}

// Nearest t in (tMin, tMax) of the sphere of radius 0.5 at the origin, or tMax when missed.
float IntersectSphere(vec3 o, vec3 d, float tMin, float tMax) {
    float a = dot(d, d);
    float b = dot(o, d);  // half the linear coefficient
    float c = dot(o, o) - 0.25;
    // b^2 - a c written as a (r^2 - |o - (b/a) d|^2) (Ray Tracing Gems, ch. 7): no
    // cancellation when the origin is far from the sphere.
    vec3 l = o - (b / a) * d;
    float disc = a * (0.25 - dot(l, l));
    if (disc < 0.0) return tMax;
    float q = -(b + (b >= 0.0 ? 1.0 : -1.0) * sqrt(disc));
    float tA = q / a;
    float tB = q != 0.0 ? c / q : tA;
    float lo = min(tA, tB);
    float hi = max(tA, tB);
    if (lo > tMin && lo < tMax) return lo;
    if (hi > tMin && hi < tMax) return hi;
    return tMax;
}

// Nearest t in (tMin, tMax) of the world sphere |p - center|^2 = r2 for the ray o + t d, with
// a = dot(d, d) and invA = 1 / a of the ray, computed once and shared by every sphere it
// meets: IntersectSphere's quadratic, in world space.
float IntersectWorldSphere(vec3 center, float r2, vec3 o, vec3 d, float a, float invA, float tMin,
                           float tMax) {
    vec3 oc = o - center;
    float b = dot(oc, d);
    float c = dot(oc, oc) - r2;
    vec3 l = oc - (b * invA) * d;
    float disc = a * (r2 - dot(l, l));
    if (disc < 0.0) return tMax;
    float q = -(b + (b >= 0.0 ? 1.0 : -1.0) * sqrt(disc));
    float tA = q * invA;
    float tB = q != 0.0 ? c / q : tA;
    float lo = min(tA, tB);
    float hi = max(tA, tB);
    if (lo > tMin && lo < tMax) return lo;
    if (hi > tMin && hi < tMax) return hi;
    return tMax;
}

// A cube or sphere with a world test in its record (SetWorldTest: an axis-aligned cube thick
// against the float spacing of its position, a sphere scaled alike on every axis) is tested
// in world space, with no transform of the ray; the same test in every kernel build, so baked
// and specialised kernels agree bit for bit.
float IntersectShape(GpuShape s, vec3 origin, vec3 dir, float tMin, float tMax) {
    if (s.worldLo.w != 0.0) {
        if (s.info.x == kShapeCube)
            return IntersectSlabs(s.worldLo.xyz, s.worldHi.xyz, origin, SlabReciprocal(dir), tMin, tMax);
        float a = dot(dir, dir);
        return IntersectWorldSphere(s.worldLo.xyz, s.worldHi.x, origin, dir, a, 1.0 / a, tMin, tMax);
    }
    vec3 o = ToObjectPoint(s, origin);
    vec3 d = ToObjectVector(s, dir);
    return s.info.x == kShapeSphere ? IntersectSphere(o, d, tMin, tMax)
                                    : IntersectCube(o, d, tMin, tMax);
}

// Whether the segment o + t d, t in (0, tMax), meets the world sphere |p - center|^2 = r2, for
// shadow rays (any hit, not the nearest), with invA = 1 / dot(d, d) of the ray: no square root
// and no division. f(t) = |o + t d - center|^2 - r2 is a convex quadratic: a root lies in the
// segment where f changes sign between its ends, or where both ends are outside and f is
// negative at the closest approach (the test of IntersectWorldSphere's discriminant). An end
// on the surface (f = 0) counts as outside, as the nearest-hit test's open interval has it.
bool SegmentMeetsWorldSphere(vec3 center, float r2, vec3 o, vec3 d, float invA, float tMax) {
    vec3 oc = o - center;
    bool startOutside = dot(oc, oc) - r2 >= 0.0;
    vec3 e = oc + tMax * d;
    bool endOutside = dot(e, e) - r2 >= 0.0;
    if (startOutside != endOutside) return true;
    if (!startOutside) return false;  // both inside: f < 0 all along
    float b = dot(oc, d);
    float tc = -b * invA;  // the closest approach
    if (tc <= 0.0 || tc >= tMax) return false;
    vec3 l = oc - (b * invA) * d;
    return dot(l, l) < r2;
}

// Whether shape s blocks the shadow ray o + t d, t in (0, tMax): world spheres by
// SegmentMeetsWorldSphere, every other shape by its nearest-hit test.
bool ShapeBlocks(GpuShape s, vec3 origin, vec3 dir, float tMax) {
    if (s.worldLo.w != 0.0 && s.info.x == kShapeSphere)
        return SegmentMeetsWorldSphere(s.worldLo.xyz, s.worldHi.x, origin, dir, 1.0 / dot(dir, dir), tMax);
    return IntersectShape(s, origin, dir, 0.0, tMax) < tMax;
}

// Machine epsilon of float32 (half an ulp of 1) and pbrt's gamma(n) = n eps / (1 - n eps),
// the bound on the relative error of n chained float operations.
const float kMachineEpsilon = 5.9604645e-8;
float Gamma(float n) { return n * kMachineEpsilon / (1.0 - n * kMachineEpsilon); }

// The hit point of a cube or sphere at distance t, reprojected onto the surface in object
// space (which removes the error of o + t d along the normal), and a bound on the error of
// each world coordinate (pbrt-v4's bounds for an affine transform of a reprojected point).
vec3 AnalyticHitPoint(GpuShape s, vec3 origin, vec3 dir, float t, out vec3 pObj,
                      out vec3 pError) {
    pObj = ToObjectPoint(s, origin) + t * ToObjectVector(s, dir);
    if (s.info.x == kShapeSphere) {
        pObj *= 0.5 / length(pObj);
    } else if (s.worldLo.w != 0.0) {  // a world slab
        // A world-slab t (IntersectShape) is off by a few ulps of the world position, a
        // large part of a thin axis in object units: the face is the one the point is
        // nearest to (or furthest beyond) in world units, each object axis scaled by its
        // world extent (one non-zero entry per column). The other coordinates are then
        // kept inside the face, so the normal (ObjectNormal, the largest coordinate's
        // axis) is that face's.
        vec3 extent = abs(s.toWorld[0].xyz) + abs(s.toWorld[1].xyz) + abs(s.toWorld[2].xyz);
        vec3 a = (abs(pObj) - 0.5) * extent;
        pObj = clamp(pObj, vec3(-0.49999997), vec3(0.49999997));
        int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
        pObj[axis] = pObj[axis] >= 0.0 ? 0.5 : -0.5;
    } else {
        // The face the slab test crossed at t: the axis whose slab bound it (entering, the
        // largest near distance; leaving from inside, the smallest far one), on the side the
        // ray meets it from. This holds however thin the box: the largest object coordinate
        // does not, since an axis scaled by 1e6 (a 1e-6 slab) carries the origin's float error
        // into object space as a whole unit, and an underside hit then took the top face.
        vec3 o = ToObjectPoint(s, origin);
        vec3 d = ToObjectVector(s, dir);
        vec3 inv = SlabReciprocal(d);
        vec3 t0 = (vec3(-0.5) - o) * inv;
        vec3 t1 = (vec3(0.5) - o) * inv;
        vec3 tNear = min(t0, t1);
        vec3 tFar = max(t0, t1);
        float enter = max(max(tNear.x, tNear.y), tNear.z);
        float exit = min(min(tFar.x, tFar.y), tFar.z);
        bool entering = abs(t - enter) <= abs(t - exit);
        int axis = entering ? (tNear.x >= tNear.y && tNear.x >= tNear.z ? 0 : (tNear.y >= tNear.z ? 1 : 2))
                            : (tFar.x <= tFar.y && tFar.x <= tFar.z ? 0 : (tFar.y <= tFar.z ? 1 : 2));
        float side = entering ? -sign(d[axis]) : sign(d[axis]);
        if (side == 0.0) side = pObj[axis] >= 0.0 ? 1.0 : -1.0;
        pObj = clamp(pObj, vec3(-0.49999997), vec3(0.49999997));
        pObj[axis] = 0.5 * side;
    }
    vec4 h = vec4(abs(pObj), 1.0);
    pError = Gamma(9.0) * vec3(dot(abs(s.toWorld[0]), h), dot(abs(s.toWorld[1]), h),
                               dot(abs(s.toWorld[2]), h));
    return ToWorldPoint(s, pObj);
}

// The hit point of a mesh triangle (object-space vertices of instance s) from the watertight
// test's barycentrics, and a bound on the error of each world coordinate. Not o + t d: on a
// sliver, t = T / det divides sums whose rounding is of the order of det itself, and o + t d
// missed 1e6:1 slivers by up to 1e-3 of their size, far past a bound from t (measured by
// validation/stress/reintersect_fuzz_test.cpp and sliver_bvh_test.cpp). Any weights give a
// point in the triangle's plane to a few ulps of the vertices: pbrt-v4's gamma(7) bound on the
// absolute sum, then the affine map's bound as in AnalyticHitPoint.
vec3 TriangleHitPoint(GpuShape s, vec3 v0, vec3 v1, vec3 v2, vec2 bary, out vec3 pObj,
                      out vec3 pError) {
    float b0 = 1.0 - bary.x - bary.y;
    pObj = b0 * v0 + bary.x * v1 + bary.y * v2;
    vec3 objError = Gamma(7.0) * (abs(b0 * v0) + abs(bary.x * v1) + abs(bary.y * v2));
    vec4 h = vec4(abs(pObj), 1.0);
    pError = (1.0 + Gamma(3.0)) * vec3(dot(abs(s.toWorld[0].xyz), objError),
                                       dot(abs(s.toWorld[1].xyz), objError),
                                       dot(abs(s.toWorld[2].xyz), objError)) +
             Gamma(9.0) * vec3(dot(abs(s.toWorld[0]), h), dot(abs(s.toWorld[1]), h),
                               dot(abs(s.toWorld[2]), h));
    return ToWorldPoint(s, pObj);
}

// The next float after v towards +inf (dir > 0) or -inf (dir < 0); v itself for dir = 0.
float NextFloat(float v, float dir) {
    if (dir == 0.0 || isinf(v)) return v;
    if (v == 0.0) return dir > 0.0 ? uintBitsToFloat(1u) : -uintBitsToFloat(1u);
    uint bits = floatBitsToUint(v);
    // Away from zero the magnitude's bits grow by one, towards zero they shrink by one.
    return uintBitsToFloat((v > 0.0) == (dir > 0.0) ? bits + 1u : bits - 1u);
}

// Spawns a ray from a surface point p with per-coordinate error bound pError: moves it
// along the geometric normal, to the side `dir` leaves towards, by the error's projection
// on the normal, then rounds each coordinate one float further away (pbrt-v4's
// OffsetRayOrigin), so the new ray cannot start behind the surface it leaves.
vec3 OffsetOrigin(vec3 p, vec3 pError, vec3 ng, vec3 dir) {
    float d = dot(abs(ng), pError);
    vec3 offset = d * ng;
    if (dot(dir, ng) < 0.0) offset = -offset;
    vec3 po = p + offset;
    for (int i = 0; i < 3; ++i) po[i] = NextFloat(po[i], offset[i]);
    return po;
}

// Outward object-space normal at an object-space point on the shape.
vec3 ObjectNormal(uint type, vec3 p) {
    if (type == kShapeSphere) return p;
    vec3 a = abs(p);
    if (a.x >= a.y && a.x >= a.z) return vec3(sign(p.x), 0.0, 0.0);
    if (a.y >= a.z) return vec3(0.0, sign(p.y), 0.0);
    return vec3(0.0, 0.0, sign(p.z));
}

#endif
