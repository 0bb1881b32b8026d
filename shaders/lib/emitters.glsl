// Sampling points on emissive cubes and spheres by area, and the matching densities.
// A cube is sampled only on the faces whose outer side the shading point sees (all six from
// inside): the others can only send their light through the cube itself, so their samples were
// wasted shadow rays (half of them on the sample scene's light, whose top is in the ceiling).
// Both shapes are affine images of canonical ones, so a uniform sample of the canonical
// surface maps to world space with the area Jacobian |det M| |M^-T n| (Nanson's formula).
// Emissive meshes (with APERTURE_MESHES defined, and the `triangles` and `emitterCdf` buffers
// declared) pick a triangle from a CDF over the triangles' world areas, then a uniform point
// on it; the density is the triangle's probability over its world area, which the host made
// proportional to the area, and which MIS recomputes the same way at BSDF hits.
// Requires `shapes` and `emitters` buffers declared by the including shader.
#ifndef APERTURE_EMITTERS_GLSL
#define APERTURE_EMITTERS_GLSL

#include "lib/intersect.glsl"
#include "lib/sampling.glsl"
#include "lib/features.glsl"  // kHasSphereEmitter, kHasCubeEmitter

// The type tests of an emitter's shape (type = GpuEmitter.info.y), constant where the scene's
// emitters are of one kind (lib/features.glsl).
bool EmitterIsCube(uint type) {
#ifdef APERTURE_MESHES
    if (type == kShapeMesh) return false;
#endif
    return kHasCubeEmitter && (!kHasSphereEmitter || type == kShapeCube);
}
bool EmitterIsSphere(uint type) {
#ifdef APERTURE_MESHES
    if (type == kShapeMesh) return false;
#endif
    return kHasSphereEmitter && (!kHasCubeEmitter || type == kShapeSphere);
}
#ifdef APERTURE_BAKED
#include "baked_emitters.glsl"  // APERTURE_BAKED_ONE_EMITTER (tracer/kernels/baked_kernel.cpp)
#endif

// Emitter e as sampling sees it (lib/motion.glsl supplies it at the shutter time).
#ifndef APERTURE_SCENE_EMITTER
#define APERTURE_SCENE_EMITTER
GpuEmitter SceneEmitter(uint e) { return emitters[e]; }
#endif

// Emitter e and its shape as sampling sees them. A baked kernel's only emitter (e is 0) is a
// constant, so the transforms below fold into the code and so do the branches on its shape
// (lavapipe runs every branch any lane of a group takes, under a mask); a moving one is read
// at the shutter time.
GpuEmitter SamplingEmitter(uint e) {
#ifdef APERTURE_BAKED_ONE_EMITTER
    return kMotionBlur ? SceneEmitter(e) : kBakedEmitter;
#else
    return SceneEmitter(e);
#endif
}

GpuShape SamplingShape(GpuEmitter em) {
#ifdef APERTURE_BAKED_ONE_EMITTER
    return kMotionBlur ? SceneShape(em.info.x) : kBakedEmitterShape;
#else
    return SceneShape(em.info.x);
#endif
}

struct EmitterSample {
    vec3 position;
    vec3 normal;     // unit, outward
    float pdfArea;   // density per world area, including the choice of this emitter
    uint shape;
};

uint SelectEmitter(float u, uint count) {
    for (uint i = 0u; i + 1u < count; ++i) {
        if (u < emitters[i].selectCdf.x) return i;
    }
    return count - 1u;
}

// World areas of the cube's faces (2 axis + side, side 1 = +0.5) that object-space point
// rObj sees from outside, 0 for the others; all six when rObj is inside. Returns their sum.
float VisibleFaceAreas(GpuEmitter em, vec3 rObj, out float area[6]) {
    float cdf[6] = float[6](em.faceCdf0.x, em.faceCdf0.y, em.faceCdf0.z, em.faceCdf0.w,
                            em.faceCdf1.x, em.faceCdf1.y);
    bool inside = all(lessThanEqual(abs(rObj), vec3(0.5)));
    float sum = 0.0;
    float below = 0.0;
    for (uint f = 0u; f < 6u; ++f) {
        uint axis = f >> 1u;
        bool seen = inside || ((f & 1u) == 1u ? rObj[axis] > 0.5 : rObj[axis] < -0.5);
        area[f] = seen ? (cdf[f] - below) * em.faceCdf1.z : 0.0;
        below = cdf[f];
        sum += area[f];
    }
    return sum;
}

// Density per world area of sampling object-space point pObj on emitter em (without the
// selection probability), for a shading point at world position ref.
float EmitterAreaPdf(GpuEmitter em, GpuShape s, vec3 pObj, vec3 ref) {
    if (EmitterIsCube(em.info.y)) {
        float area[6];
        return 1.0 / VisibleFaceAreas(em, ToObjectPoint(s, ref), area);
    }
    // Uniform on the canonical sphere (area pi), scaled by the Jacobian at this point.
    float jacobian = em.faceCdf1.z * length(ToWorldNormal(s, 2.0 * pObj));
    return kInvPi / jacobian;
}

#ifdef APERTURE_MESHES
#include "lib/triangle.glsl"

// Probability that a mesh emitter's sampling picks its triangle `triangle` (a global index).
float MeshTriangleProbability(GpuEmitter em, uint triangle) {
    uint k = floatBitsToUint(em.faceCdf0.x) + (triangle - em.info.z);
    float below = triangle == em.info.z ? 0.0 : emitterCdf[k - 1u];
    return emitterCdf[k] - below;
}

float TriangleWorldArea(GpuShape s, GpuTriangle tri) {
    vec3 p0 = ToWorldPoint(s, tri.v0.xyz);
    return 0.5 * length(cross(ToWorldPoint(s, tri.v1.xyz) - p0, ToWorldPoint(s, tri.v2.xyz) - p0));
}

// Density per world area (without the selection probability) of sampling the hit point
// pObj (on `triangle` for meshes) on emitter em from shading point ref: what MIS needs at a
// BSDF-sampled hit.
float EmitterHitAreaPdf(GpuEmitter em, GpuShape s, vec3 pObj, uint triangle, vec3 ref) {
    if (em.info.y != kShapeMesh) return EmitterAreaPdf(em, s, pObj, ref);
    return MeshTriangleProbability(em, triangle) / TriangleWorldArea(s, triangles[triangle]);
}

EmitterSample SampleMeshEmitter(GpuEmitter em, GpuShape s, vec3 u, float selection) {
    // Smallest k with u.x < cdf[k]: the CDF's last entry is 1, so k < count.
    uint first = floatBitsToUint(em.faceCdf0.x);
    uint lo = 0u, hi = em.info.w - 1u;
    while (lo < hi) {
        uint mid = (lo + hi) >> 1u;
        if (u.x < emitterCdf[first + mid]) {
            hi = mid;
        } else {
            lo = mid + 1u;
        }
    }
    uint triangle = em.info.z + lo;
    GpuTriangle tri = triangles[triangle];
    vec2 b = SampleTriangleBarycentrics(u.yz);
    vec3 pObj = (1.0 - b.x - b.y) * tri.v0.xyz + b.x * tri.v1.xyz + b.y * tri.v2.xyz;
    EmitterSample r;
    r.position = ToWorldPoint(s, pObj);
    r.normal = normalize(ToWorldNormal(s, cross(tri.v1.xyz - tri.v0.xyz, tri.v2.xyz - tri.v0.xyz)));
    r.pdfArea = selection * MeshTriangleProbability(em, triangle) / TriangleWorldArea(s, tri);
    r.shape = em.info.x;
    return r;
}
#else
float EmitterHitAreaPdf(GpuEmitter em, GpuShape s, vec3 pObj, uint triangle, vec3 ref) {
#ifdef APERTURE_BAKED_ONE_EMITTER
    // The hit emitter is the only one: constants fold its transforms (perf, docs/notes/ceiling.md).
    if (!kMotionBlur) return EmitterAreaPdf(kBakedEmitter, kBakedEmitterShape, pObj, ref);
#endif
    return EmitterAreaPdf(em, s, pObj, ref);
}
#endif

// A point on emitter e for light arriving at world position ref; pdfArea includes the
// probability `selection` of having chosen e ([light-sampling]: lib/light_sampling.glsl
// passes its own; SampleEmitter below the power table's).
EmitterSample SampleEmitterSelected(uint e, vec3 u, vec3 ref, float selection) {
    GpuEmitter em = SamplingEmitter(e);
    GpuShape s = SamplingShape(em);
#ifdef APERTURE_MESHES
    if (em.info.y == kShapeMesh) return SampleMeshEmitter(em, s, u, selection);
#endif
    vec3 pObj;
    vec3 nObj;
    float pdfArea;
    if (EmitterIsCube(em.info.y)) {
        // Pick a visible face by world area, then a uniform point on it.
        float area[6];
        float visible = VisibleFaceAreas(em, ToObjectPoint(s, ref), area);
        float target = u.x * visible;
        uint face = 5u;
        float running = 0.0;
        for (uint f = 0u; f < 6u; ++f) {
            running += area[f];
            if (area[f] > 0.0 && target < running) {
                face = f;
                break;
            }
            if (area[f] > 0.0) face = f;  // rounding: the last visible face
        }
        pdfArea = 1.0 / visible;
        uint axis = face >> 1u;
        float side = (face & 1u) == 1u ? 0.5 : -0.5;
        vec3 q = vec3(u.y - 0.5, u.z - 0.5, 0.0);
        pObj = axis == 0u ? vec3(side, q.x, q.y) : (axis == 1u ? vec3(q.x, side, q.y)
                                                               : vec3(q.x, q.y, side));
        nObj = vec3(0.0);
        nObj[axis] = 2.0 * side;
    } else {
        nObj = SampleUniformSphere(u.yz);
        pObj = 0.5 * nObj;
        pdfArea = EmitterAreaPdf(em, s, pObj, ref);
    }
    EmitterSample r;
    r.position = ToWorldPoint(s, pObj);
    r.normal = normalize(ToWorldNormal(s, nObj));
    r.pdfArea = selection * pdfArea;
    r.shape = em.info.x;
    return r;
}

EmitterSample SampleEmitter(uint e, vec3 u, vec3 ref) {
#ifdef APERTURE_BAKED_ONE_EMITTER
    if (!kMotionBlur) return SampleEmitterSelected(e, u, ref, SelectionProbability(kBakedEmitter));
#endif
    return SampleEmitterSelected(e, u, ref, SelectionProbability(SceneEmitter(e)));
}

#endif
