// Next-event estimation's choice of emitter and of a point on it, and the matching density at
// a BSDF-sampled emitter hit (`aperture render --light-sampling`):
// - area (the default): lib/emitters.glsl as it always was: an emitter from the power table
//   (area times luminance), a uniform point on its surface (on a box, on the faces the
//   shading point sees);
// - solid-angle: the emitter chosen by an estimate of its contribution at the shading point,
//   luminance times the solid angle it subtends (clamped to 2 pi); then a direction uniform in
//   what it subtends: the cone of a sphere (pbrt-v4's Sphere::Sample from a reference point;
//   an ellipsoid's uniform in object space, then mapped to the world), the spherical
//   rectangle (Urena, Fajardo and King 2013, "An Area-Preserving Parametrization for
//   Spherical Rectangles") of one of a box's visible faces, the face chosen by its projected
//   solid angle (cheap: only the chosen face's rectangle is built, at a BSDF hit the hit face's;
//   an axis-aligned box by its world faces, lib/box_faces.glsl).
//   Where that is not possible (the point inside the emitter, a mesh) or not accurate in
//   float (a face of under kMinRectangleSolidAngle), the area density is used, and the MIS
//   side makes the same choice, from the same face and point, so both agree.
// Every density here is per solid angle at the shading point and includes the selection.
// Requires what lib/emitters.glsl requires.
#ifndef APERTURE_LIGHT_SAMPLING_GLSL
#define APERTURE_LIGHT_SAMPLING_GLSL

#include "lib/box_faces.glsl"
#include "lib/emitters.glsl"
#include "lib/light_face_density.glsl"
#include "lib/sampling.glsl"

vec3 ShapeCentre(GpuShape s) { return vec3(s.toWorld[0].w, s.toWorld[1].w, s.toWorld[2].w); }

// ---- Spheres and ellipsoids: the cone of directions (pbrt-v4 Sphere::Sample with a
// reference point). An evenly scaled sphere's cone is built in world space. An ellipsoid's is
// the canonical sphere's (radius 0.5) seen from the object-space point r = L^-1 (ref - c), L
// the linear part of toWorld: uniform in object directions w, hence of world density
// (1 / solidAngle) |L w|^3 / |det L| (the Jacobian of w -> L w / |L w| is |det L| / |L w|^3).

struct SphereCone {
    vec3 centre;
    float radius;
    float sin2ThetaMax;
    float cosThetaMax;
    float solidAngle;  // in the cone's space; 0: no cone (the point inside)
    vec3 from;         // the reference point in the cone's space
    bool objectSpace;  // an ellipsoid's: centre, radius and from in object space
};

SphereCone MakeCone(vec3 centre, float radius, vec3 from, bool objectSpace) {
    SphereCone c;
    c.centre = centre;
    c.radius = radius;
    c.from = from;
    c.objectSpace = objectSpace;
    c.solidAngle = 0.0;
    c.sin2ThetaMax = 0.0;
    c.cosThetaMax = 1.0;
    float dist2 = dot(c.centre - from, c.centre - from);
    if (dist2 <= c.radius * c.radius * 1.0001) return c;
    c.sin2ThetaMax = c.radius * c.radius / dist2;
    c.cosThetaMax = sqrt(max(0.0, 1.0 - c.sin2ThetaMax));
    // 1 - cos = sin^2 / (1 + cos): no cancellation for any cone size (exact, unlike the
    // small-angle 0.5 sin^2, which is 1.7e-4 off at pbrt's 1.5 degree switch).
    c.solidAngle = kTwoPi * c.sin2ThetaMax / (1.0 + c.cosThetaMax);
    return c;
}

SphereCone ConeOf(GpuShape s, vec3 ref) {
    // Column lengths of the linear map: its scale along each object axis.
    vec3 l = vec3(length(ToWorldVector(s, vec3(1, 0, 0))), length(ToWorldVector(s, vec3(0, 1, 0))),
                  length(ToWorldVector(s, vec3(0, 0, 1))));
    bool evenScale = max(l.x, max(l.y, l.z)) - min(l.x, min(l.y, l.z)) <= 1e-5 * max(l.x, max(l.y, l.z));
    // One MakeCone on either side: lavapipe would run two under a mask.
    return MakeCone(evenScale ? ShapeCentre(s) : vec3(0.0),
                    evenScale ? 0.5 * (l.x + l.y + l.z) / 3.0 : 0.5,
                    evenScale ? ref : ToObjectPoint(s, ref), !evenScale);
}

// Density per world solid angle of the cone's direction through q (a point of the cap, in the
// cone's space); detL = |det L| of the shape's linear map.
float ConeDirectionPdf(SphereCone c, GpuShape s, float detL, vec3 q) {
    if (!c.objectSpace) return 1.0 / c.solidAngle;
    float lw = length(ToWorldVector(s, normalize(q - c.from)));
    return lw * lw * lw / (detL * c.solidAngle);
}

// A point on the cap the cone sees, uniform in the cone's solid angle, in the cone's space;
// normal outward.
vec3 SampleCone(SphereCone c, vec2 u, out vec3 normal) {
    float sinThetaMax = sqrt(c.sin2ThetaMax);
    // Every term without cancellation: 1 - cos theta = u (1 - cos theta_max), with
    // 1 - cos theta_max = sin^2 / (1 + cos); sin^2 theta = (1 - cos)(1 + cos); and
    // 1 - sin^2 theta / sin^2 theta_max = (cos theta - cos theta_max)(cos theta + cos theta_max)
    // / sin^2 theta_max = (1 - u)(cos theta + cos theta_max) / (1 + cos theta_max). Computed as
    // 1 - cos^2 and 1 - ratio, float rounding made sin^2 theta exceed sin^2 theta_max near u = 1,
    // which put the sample on the silhouette, where pdfArea's cosine is 0 (0.2-5.7 relative
    // error of NEE's density on lavapipe, 0.49 on NVIDIA).
    float oneMinusCos = u.x * (c.sin2ThetaMax / (1.0 + c.cosThetaMax));
    float cosTheta = 1.0 - oneMinusCos;
    float sin2Theta = oneMinusCos * (2.0 - oneMinusCos);
    float belowSilhouette = (1.0 - u.x) * (cosTheta + c.cosThetaMax) / (1.0 + c.cosThetaMax);
    // Angle at the centre between the axis (towards ref) and the point.
    float cosAlpha = sin2Theta / sinThetaMax + cosTheta * sqrt(max(0.0, belowSilhouette));
    float sinAlpha = sqrt(max(0.0, 1.0 - cosAlpha * cosAlpha));
    float phi = kTwoPi * u.y;
    vec3 w = vec3(sinAlpha * cos(phi), sinAlpha * sin(phi), cosAlpha);
    normal = FrameFromNormal(normalize(c.centre - c.from)) * -w;
    return c.centre + c.radius * normal;
}

// ---- Emitter choice by estimated contribution.

// Luminance times an estimate of the solid angle emitter e subtends at ref, clamped to 2 pi:
// exact for a sphere's cone, an ellipsoid's cone times the Jacobian on its axis, the faces'
// choice weights (projected areas over distance squared) for a box, a quarter of the area (a
// convex body's mean projected area) over the squared distance to the centre otherwise. Any
// positive weight keeps the estimate unbiased; these make it efficient.
float ContributionWeight(uint e, vec3 ref) {
    GpuEmitter em = SamplingEmitter(e);
    GpuShape s = SamplingShape(em);
    float omega;
    if (EmitterIsSphere(em.info.y) && ConeOf(s, ref).solidAngle > 0.0) {
        SphereCone c = ConeOf(s, ref);
        // An ellipsoid's: as if its world density were the one on the axis everywhere.
        omega = c.objectSpace ? 1.0 / ConeDirectionPdf(c, s, em.faceCdf1.z, c.centre)
                              : c.solidAngle;
    } else if (EmitterIsCube(em.info.y) && OutsideBox(s, ref)) {
        float weight[6], area[6];
        omega = BoxFaceWeights(em, s, ref, weight, area);
    } else {
        vec3 toCentre = ShapeCentre(s) - ref;
        omega = 0.25 * em.selectCdf.z / max(dot(toCentre, toCentre), 1e-30);
    }
    return max(em.selectCdf.y, 1e-6) * clamp(omega, 1e-30, kTwoPi);
}

// Probability that the contribution-weighted choice at ref picks emitter e.
float ContributionProbability(uint e, uint count, vec3 ref) {
    if (count <= 1u) return 1.0;
    float total = 0.0;
    for (uint i = 0u; i < count; ++i) total += ContributionWeight(i, ref);
    return ContributionWeight(e, ref) / total;
}

uint SelectEmitterByContribution(float u, uint count, vec3 ref, out float probability) {
    probability = 1.0;
    if (count <= 1u) return 0u;
    float total = 0.0;
    for (uint i = 0u; i < count; ++i) total += ContributionWeight(i, ref);
    float target = u * total, running = 0.0;
    for (uint i = 0u; i + 1u < count; ++i) {
        float w = ContributionWeight(i, ref);
        running += w;
        if (target < running) {
            probability = w / total;
            return i;
        }
    }
    probability = ContributionWeight(count - 1u, ref) / total;
    return count - 1u;
}

// ---- Solid-angle sampling of one emitter, and its density at a hit.

// Density per solid angle at ref of sampling world point p (normal cos cosLight to the ray,
// distance t) on emitter e, without the choice of e.
// The density per solid angle with which SampleSphereCone, or the area sampler where ref is
// inside the sphere, draws world point p (object point pObj) of sphere emitter em with shape s.
float SphereSolidAnglePdf(GpuEmitter em, GpuShape s, vec3 ref, vec3 p, vec3 pObj, float t, float cosLight) {
    SphereCone c = ConeOf(s, ref);
    // A BSDF ray from ref meets the cap the cone sees first: the hit is in the cone.
    if (c.solidAngle > 0.0) return ConeDirectionPdf(c, s, em.faceCdf1.z, c.objectSpace ? pObj : p);
    return EmitterHitAreaPdf(em, s, pObj, 0u, ref) * t * t / max(cosLight, 1e-12);
}

float EmitterSolidAnglePdf(uint e, vec3 ref, vec3 p, vec3 pObj, uint triangle, float t, float cosLight) {
    GpuEmitter em = SamplingEmitter(e);
    GpuShape s = SamplingShape(em);
    if (EmitterIsSphere(em.info.y)) {
        return SphereSolidAnglePdf(em, s, ref, p, pObj, t, cosLight);
    } else if (EmitterIsCube(em.info.y) && OutsideBox(s, ref)) {
        float weight[6], area[6];
        float sum = BoxFaceWeights(em, s, ref, weight, area);
        uint hit = BoxFaceOf(s, p, pObj);
        float hitWeight = 0.0, hitArea = 0.0;
        for (uint f = 0u; f < 6u; ++f) {  // not weight[hit]: a per-lane gather on lavapipe
            if (f == hit) {
                hitWeight = weight[f];
                hitArea = area[f];
            }
        }
        if (hitWeight <= 0.0) return 0.0;  // a face ref does not see: never sampled
        // The hit face's rectangle, as sampling built it for the same face and ref.
        SphericalRectangle rect = BoxFaceRectangle(s, hit, ref);
        if (rect.solidAngle >= kMinRectangleSolidAngle) return (hitWeight / sum) / rect.solidAngle;
        return (hitWeight / sum) / hitArea * t * t / max(cosLight, 1e-12);
    }
    return EmitterHitAreaPdf(em, s, pObj, triangle, ref) * t * t / max(cosLight, 1e-12);
}

// A density per solid angle at ref as a density per area at an emitter point (position, unit
// normal): pdf |cos| / distance^2.
float SolidAngleToAreaPdf(float pdf, vec3 position, vec3 normal, vec3 ref) {
    vec3 toLight = position - ref;
    float dist2 = dot(toLight, toLight);
    return pdf * abs(dot(normal, toLight)) / (dist2 * sqrt(dist2));
}

// A point on sphere (or ellipsoid) emitter em with shape s, uniform in the cone it subtends at
// ref, with pdfSolid its density per world solid angle (without the emitter's choice); false
// where ref is inside it (no cone): the caller samples by area instead, as
// SphereSolidAnglePdf assumes.
bool SampleSphereCone(GpuEmitter em, GpuShape s, vec2 u, vec3 ref, inout EmitterSample r,
                      out float pdfSolid) {
    pdfSolid = 0.0;
    SphereCone c = ConeOf(s, ref);
    if (c.solidAngle <= 0.0) return false;
    vec3 q = SampleCone(c, u, r.normal);
    pdfSolid = ConeDirectionPdf(c, s, em.faceCdf1.z, q);
    r.position = q;
    if (c.objectSpace) {
        r.position = ToWorldPoint(s, q);
        r.normal = normalize(ToWorldNormal(s, r.normal));
    }
    return true;
}

// A point on emitter e by solid angle from ref (u.x: face or triangle, u.yz: the point),
// with pdfArea = its solid-angle density (times `selection`) converted to area at the point.
EmitterSample SampleEmitterSolidAngle(uint e, vec3 u, vec3 ref, float selection, out LightFaceDensity reuse) {
    reuse.face = kNoLightFace;
    reuse.pdf = 0.0;
    GpuEmitter em = SamplingEmitter(e);
    GpuShape s = SamplingShape(em);
    EmitterSample r;
    r.shape = em.info.x;
    float pdfSolid = 0.0;
    // Where the cone or the rectangles do not apply, the area sampler, called once below
    // (lavapipe would run each inlined copy).
    bool byArea = true;
    if (EmitterIsSphere(em.info.y)) {
        byArea = !SampleSphereCone(em, s, u.yz, ref, r, pdfSolid);
    } else if (EmitterIsCube(em.info.y) && OutsideBox(s, ref)) {
        float weight[6], area[6];
        float sum = BoxFaceWeights(em, s, ref, weight, area);
        // The last visible face whose interval starts at or below the target (rounding at the
        // top: the last visible face). No break and no index that differs between lanes:
        // lavapipe then unrolls the loop, where weight[face] would be a per-lane gather.
        float target = u.x * sum, running = 0.0, chosenWeight = 0.0, chosenArea = 0.0;
        uint face = 6u;
        for (uint f = 0u; f < 6u; ++f) {
            if (weight[f] > 0.0 && running <= target) {
                face = f;
                chosenWeight = weight[f];
                chosenArea = area[f];
            }
            running += weight[f];
        }
        if (face < 6u) {  // else it sees no face (it is on one): by area
            // Only the chosen face's rectangle is built (lavapipe ran every face's for a group).
            SphericalRectangle rect = BoxFaceRectangle(s, face, ref);
            r.normal = BoxFaceNormal(s, face);
            float choice = chosenWeight / sum;
            if (rect.solidAngle >= kMinRectangleSolidAngle) {
                r.position = SampleSphericalRectangle(rect, u.yz);
                pdfSolid = choice / rect.solidAngle;
                reuse.face = LightFaceKey(e, face);
                reuse.pdf = selection * pdfSolid;
            } else {
                r.position = rect.o + (rect.x0 + u.y * (rect.x1 - rect.x0)) * rect.x +
                             (rect.y0 + u.z * (rect.y1 - rect.y0)) * rect.y + rect.z0 * rect.z;
                r.pdfArea = selection * choice / chosenArea;
                pdfSolid = -1.0;  // by area on the face: pdfArea is set
            }
            byArea = false;
        }
    }
    if (byArea) return SampleEmitterSelected(e, u, ref, selection);
    if (pdfSolid >= 0.0) r.pdfArea = SolidAngleToAreaPdf(selection * pdfSolid, r.position, r.normal, ref);
    return r;
}

// ---- What the path calls: uLight = (emitter choice, part, point), as SampleLight returns it.

// reuse: what a later MIS at an emitter hit from ref may take instead of LightHitPdf.
EmitterSample SampleLightFrom(uint lightSampling, vec4 uLight, uint count, vec3 ref, out uint emitter,
                              out LightFaceDensity reuse) {
    reuse.face = kNoLightFace;
    reuse.pdf = 0.0;
    if (lightSampling == kLightSamplingSolidAngle) {
        float selection;
        emitter = SelectEmitterByContribution(uLight.x, count, ref, selection);
        return SampleEmitterSolidAngle(emitter, uLight.yzw, ref, selection, reuse);
    }
    emitter = SelectEmitter(uLight.x, count);
    if (lightSampling == kLightSamplingMixed) {
        // Spheres by their cone (far less noise than by area where a sphere is small or near,
        // for the cost of one cone), the rest as the area sampler does: the choice by power
        // stays, so a scene without sphere emitters renders as with area.
        GpuEmitter em = SamplingEmitter(emitter);
        GpuShape s = SamplingShape(em);
        EmitterSample r;
        r.shape = em.info.x;
        float pdfSolid;
        if (EmitterIsSphere(em.info.y) && SampleSphereCone(em, s, uLight.zw, ref, r, pdfSolid)) {
            float selection = SelectionProbability(SceneEmitter(emitter));
            r.pdfArea = SolidAngleToAreaPdf(selection * pdfSolid, r.position, r.normal, ref);
            return r;
        }
    }
    return SampleEmitter(emitter, uLight.yzw, ref);
}

// MIS: the density per solid angle with which next-event estimation from `ref` would have
// produced this emitter hit (emitter e, shape s, world point p, object point pObj, distance
// t, |cos| at the emitter). The area branch is the megakernel's expression, unchanged.
float LightHitPdf(uint lightSampling, uint e, GpuShape s, vec3 p, vec3 pObj, uint triangle, vec3 ref, float t,
                  float cosLight, uint count, LightFaceDensity reuse) {
    GpuEmitter em = SceneEmitter(e);
    // Only the solid-angle sampler leaves a density to reuse, and only for a box face.
    if (kReuseLightDensity && lightSampling == kLightSamplingSolidAngle && reuse.face != kNoLightFace &&
        reuse.face == LightFaceKey(e, BoxFaceOf(SamplingShape(SamplingEmitter(e)), p, pObj))) {
        return reuse.pdf;
    }
    if (lightSampling == kLightSamplingSolidAngle) {
        return ContributionProbability(e, count, ref) * EmitterSolidAnglePdf(e, ref, p, pObj, triangle, t, cosLight);
    }
    if (lightSampling == kLightSamplingMixed && EmitterIsSphere(em.info.y)) {
        GpuEmitter sampling = SamplingEmitter(e);
        return SelectionProbability(em) *
               SphereSolidAnglePdf(sampling, SamplingShape(sampling), ref, p, pObj, t, cosLight);
    }
    float areaPdf = EmitterHitAreaPdf(em, s, pObj, triangle, ref);
    return SelectionProbability(em) * areaPdf * t * t / max(cosLight, 1e-12);
}

#endif
