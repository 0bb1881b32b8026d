// Ray intersection with the format's analytic shapes, in object space: the world ray is
// mapped by the shape's inverse affine transform without renormalising, so t stays a world
// distance. Requires a `shapes` buffer of GpuShape declared by the including shader.
#ifndef APERTURE_INTERSECT_GLSL
#define APERTURE_INTERSECT_GLSL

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
// Normals map by the inverse transpose: transpose(toObject) * n.
vec3 ToWorldNormal(GpuShape s, vec3 n) {
    return n.x * s.toObject[0].xyz + n.y * s.toObject[1].xyz + n.z * s.toObject[2].xyz;
}

// Nearest t in (tMin, tMax) of the cube [-0.5, 0.5]^3, or tMax when missed.
float IntersectCube(vec3 o, vec3 d, float tMin, float tMax) {
    vec3 inv = 1.0 / d;
    vec3 t0 = (vec3(-0.5) - o) * inv;
    vec3 t1 = (vec3(0.5) - o) * inv;
    vec3 tNear = min(t0, t1);
    vec3 tFar = max(t0, t1);
    float enter = max(max(tNear.x, tNear.y), tNear.z);
    float exit = min(min(tFar.x, tFar.y), tFar.z);
    if (enter > exit) return tMax;
    if (enter > tMin && enter < tMax) return enter;
    if (exit > tMin && exit < tMax) return exit;
    return tMax;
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

float IntersectShape(GpuShape s, vec3 origin, vec3 dir, float tMin, float tMax) {
    vec3 o = ToObjectPoint(s, origin);
    vec3 d = ToObjectVector(s, dir);
    return s.info.x == kShapeSphere ? IntersectSphere(o, d, tMin, tMax)
                                    : IntersectCube(o, d, tMin, tMax);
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
