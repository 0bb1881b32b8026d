#version 460
// Megakernel path tracer: one thread per pixel runs `samples` complete paths and adds each
// to the film in sample order, so the sums are the same whatever the batch sizes.
// Unidirectional path tracing with next-event estimation on emissive shapes and MIS
// (power heuristic) between light and BSDF sampling; Russian roulette after 3 bounces.
#extension GL_GOOGLE_include_directive : require

#include "shared/gpu_types.h"

layout(local_size_x = kWorkgroupSize, local_size_y = kWorkgroupSize) in;

layout(std430, binding = kBindingShapes) readonly buffer Shapes { GpuShape shapes[]; };
layout(std430, binding = kBindingMaterials) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = kBindingEmitters) readonly buffer Emitters { GpuEmitter emitters[]; };
layout(std430, binding = kBindingFilmSum) buffer FilmSum { vec4 filmSum[]; };
layout(std430, binding = kBindingFilmSumSq) buffer FilmSumSq { vec4 filmSumSq[]; };
layout(std430, binding = kBindingCounters) buffer Counters { GpuCounters counters; };
layout(std430, binding = kBindingTopNodes) readonly buffer TopNodes { GpuBvhNode topNodes[]; };
layout(std430, binding = kBindingTopShapes) readonly buffer TopShapes { uint topShapes[]; };
layout(std430, binding = kBindingMeshNodes) readonly buffer MeshNodes { GpuBvhNode meshNodes[]; };
layout(std430, binding = kBindingTriangles) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = kBindingTriangleNormals) readonly buffer TriangleNormals {
    GpuTriangleNormals triangleNormals[];
};
layout(std430, binding = kBindingEmitterCdf) readonly buffer EmitterCdf { float emitterCdf[]; };
layout(push_constant) uniform Push { GpuPushConstants pc; };
// Specialization constant 0: the top-level BVH is one leaf (set by PathTracer).
layout(constant_id = 0) const bool kTopIsLeaf = false;
// 1-5: the scene's features (tracer/render/kernel_features.h). Each defaults to on, the generic
// kernel; off, the driver removes that material's or the lens's code from the pipeline.
layout(constant_id = 1) const bool kHasMirror = true;
layout(constant_id = 2) const bool kHasDielectric = true;
layout(constant_id = 3) const bool kHasPhong = true;
layout(constant_id = 4) const bool kHasMedium = true;
layout(constant_id = 5) const bool kHasThinLens = true;
// 10: motion blur (lib/motion.glsl); 11-13: where shapes and materials are read from
// (lib/placement.glsl).
// 14: path regeneration (PathState): on where idle SIMD lanes cost time (GPUs); off on
// lavapipe, which runs every branch under a mask and so would pay the restart code in every
// iteration (bench/NOTES.md).
layout(constant_id = 14) const bool kRegeneratePaths = false;
#define APERTURE_HAS_PHONG kHasPhong

// Built twice: with APERTURE_MESHES (scenes with meshes) and without, so that scenes of cubes
// and spheres carry no triangle code (on lavapipe its mere presence costs about 40%).
#include "lib/placement.glsl"  // PlacedShape, PlacedMaterial: --geometry
#include "lib/motion.glsl"  // next: it supplies SceneShape and SceneEmitter to the others
#include "lib/bsdf.glsl"
#include "lib/bvh.glsl"
#include "lib/emitters.glsl"
#include "lib/light_sampling.glsl"  // [light-sampling] --light-sampling area|solid-angle
#include "lib/intersect.glsl"
#include "lib/medium.glsl"
#include "lib/rng.glsl"
#include "lib/sampler.glsl"  // [sampler] every random decision goes through it
#include "lib/sampling.glsl"

#ifdef APERTURE_BAKED
// A small scene compiled in (tracer/render/baked_kernel.cpp): BakedNearest and BakedOccluded
// test each shape in turn, written out with the shape as a constant, so each transform folds
// into the code. Only these loops are baked: lookups by a computed index (the hit shape, its
// material) still read the buffers, since a constant array indexed at run time would be
// copied into every invocation's private memory.
#include "baked_scene.glsl"
#define APERTURE_EMITTER_COUNT kBakedEmitterCount
#else
#define APERTURE_EMITTER_COUNT pc.params.w
#endif

shared uint sRays;
shared uint sNonFinite;
shared uint sPathLength[kPathLengthBins];

const float kNoHit = 3.0e38;

// Nearest hit along the ray through the top-level BVH; returns its distance (kNoHit when
// none), shape index and, for meshes, the triangle and its barycentrics.
// When the top level is a single leaf (small scenes, see BuildGpuScene), a plain loop over
// the shapes: it skips the node and the shape-index indirection, which cost the sample scene
// 13% of its instructions on lavapipe (bench/NOTES.md).
float Trace(vec3 origin, vec3 dir, out uint hitShape, out uint hitTriangle, out vec2 hitBary) {
#ifndef APERTURE_MESHES
    if (kTopIsLeaf) {
        hitTriangle = 0u;
        hitBary = vec2(0.0);
        float tBest = kNoHit;
        hitShape = 0u;
#ifdef APERTURE_BAKED
        BakedNearest(origin, dir, tBest, hitShape);
#else
        for (uint i = 0u; i < pc.params.z; ++i) {
            float t = IntersectShape(SceneShape(i), origin, dir, 0.0, tBest);
            if (t < tBest) {
                tBest = t;
                hitShape = i;
            }
        }
#endif
        return tBest;
    }
#endif
    return TraceScene(origin, dir, kNoHit, false, hitShape, hitTriangle, hitBary);
}

bool Occluded(vec3 origin, vec3 dir, float tMax) {
#ifndef APERTURE_MESHES
    if (kTopIsLeaf) {
#ifdef APERTURE_BAKED
        return BakedOccluded(origin, dir, tMax);
#else
        for (uint i = 0u; i < pc.params.z; ++i) {
            if (IntersectShape(SceneShape(i), origin, dir, 0.0, tMax) < tMax) return true;
        }
        return false;
#endif
    }
#endif
    uint shape, triangle;
    vec2 bary;
    return TraceScene(origin, dir, tMax, true, shape, triangle, bary) < tMax;
}


bool IsFinite(vec3 v) {
    // Bit tests: the compiler may assume arithmetic never yields NaN and drop isnan().
    uvec3 bits = floatBitsToUint(v) & 0x7f800000u;
    return all(notEqual(bits, uvec3(0x7f800000u)));
}

vec3 CameraRay(vec4 u, uvec2 pixel, out vec3 origin) {
    CameraState cam = CameraAt();  // the push constants' camera unless it moves (motion.glsl)
    vec2 film = vec2(pixel) + u.xy;
    float sx = 2.0 * film.x / float(pc.image.x) - 1.0;
    float sy = 1.0 - 2.0 * film.y / float(pc.image.y);
    vec3 onPlane = cam.eye.xyz + cam.eye.w * (cam.forward.xyz + cam.right.xyz * (cam.forward.w * sx) +
                                              cam.up.xyz * (cam.right.w * sy));
    float lensRadius = cam.up.w;
    if (kHasThinLens && lensRadius > 0.0) {
        vec3 focus = cam.eye.xyz + normalize(onPlane - cam.eye.xyz) * cam.focus;
        vec2 d = SampleConcentricDisk(u.zw);
        origin = onPlane + lensRadius * (cam.right.xyz * d.x + cam.up.xyz * d.y);
        return normalize(focus - origin);
    }
    origin = cam.eye.xyz;
    return normalize(onPlane - cam.eye.xyz);
}

// Russian roulette from the fourth bounce: unbiased, keeps deep paths only in proportion
// to their weight. False when the path ends.
bool Survives(uint bounce, float u, inout vec3 throughput) {
    if (bounce < 3u) return true;
    float survive = min(0.95, max(throughput.x, max(throughput.y, throughput.z)));
    if (u >= survive) return false;
    throughput /= survive;
    return true;
}

// A camera path in flight. Bounce advances it by one vertex; main() either runs each sample's
// path to its end before the next (the default) or, with path regeneration, starts a lane's
// next sample as soon as its path ends, so that a subgroup runs for about the mean of its
// lanes' path lengths instead of the longest one's (Russian roulette makes these far apart).
struct PathState {
    vec3 origin;
    vec3 dir;
    vec3 radiance;
    vec3 throughput;
    float prevPdf;      // solid-angle density of the last BSDF sample
    vec3 prevPoint;     // where that sample was drawn: light pdfs depend on it
    bool prevSpecular;  // camera rays and delta lobes: no MIS on the next emitter hit
    uint medium;        // material whose interior the path is in (entered by refraction)
    uint bounce;
    uint surfacesHit;   // vertices reached: surface hits and medium scattering events
    Sampler rng;        // [sampler] the sample's random numbers (lib/sampler.glsl)
};

PathState StartPath(Sampler rng, uvec2 pixel) {
    PathState st;
    if (kMotionBlur) gShutterTime = SampleShutterTime(rng);  // [sampler]
    st.dir = CameraRay(SampleCamera(rng), pixel, st.origin);   // [sampler]
    st.radiance = vec3(0.0);
    st.throughput = vec3(1.0);
    st.prevPdf = 0.0;
    st.prevPoint = vec3(0.0);
    st.prevSpecular = true;
    st.medium = kNoMedium;
    st.bounce = 0u;
    st.surfacesHit = 0u;
    st.rng = rng;
    return st;
}

// One vertex of the path; false when the path has ended (its estimate is then st.radiance).
bool Bounce(inout PathState st, inout uint rays) {
    uint shapeIndex, hitTriangle;
    vec2 hitBary;
    float t = Trace(st.origin, st.dir, shapeIndex, hitTriangle, hitBary);
    rays += 1u;
    bool scattered = false;
    if (kHasMedium && st.medium != kNoMedium) {
        if (t == kNoHit) return false;  // slipped out of a closed object: nothing to add
        vec4 um = SampleFreeFlight(st.rng, st.bounce);  // [sampler] channel, distance, direction
        scattered = SampleMedium(PlacedMaterial(st.medium), t, um.xy, st.throughput, t);
        if (scattered) {
            // Isotropic scattering. No light sample here: every emitter lies beyond the
            // object's smooth (delta) boundary, so only the continued path can reach one.
            st.surfacesHit = st.bounce + 1u;
            if (st.bounce >= pc.params.y || pc.mode.x == kIntegratorDirect) return false;
            st.origin += t * st.dir;
            st.dir = SampleUniformSphere(um.zw);
            st.prevSpecular = true;
            if (!Survives(st.bounce, SampleRouletteAfterScatter(st.rng, st.bounce), st.throughput)) return false;  // [sampler]
            ++st.bounce;
            return true;
        }
    }
    if (t == kNoHit) return false;
    st.surfacesHit = st.bounce + 1u;
    GpuShape shape = SceneShape(shapeIndex);  // at the shutter time with motion blur
    GpuMaterial mat = PlacedMaterial(shape.info.y);
    vec3 pObj, pError;
    vec3 p;
    if (shape.info.x == kShapeMesh) {
        // Triangles: from the barycentrics, not o + t d: on slivers t is off by up to
        // 0.4% and o + t d can land on the wrong side (validation/stress, re-intersection).
        GpuTriangle tri = triangles[hitTriangle];
        p = TriangleHitPoint(shape, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, hitBary, pObj, pError);
    } else {
        p = AnalyticHitPoint(shape, st.origin, st.dir, t, pObj, pError);
    }
    vec3 ns;  // shading normal, on the side of ng
    vec3 ng = HitNormals(shape, pObj, hitTriangle, hitBary, ns);

    // Emitters shine from both sides and end the path.
    if (shape.info.z != kNoEmitter) {
        float weight = 1.0;
        if (!st.prevSpecular) {
            // [light-sampling] The density NEE from prevPoint gives this hit (same strategy).
            float lightPdf = LightHitPdf((pc.mode.z >> 4u) & 0xfu, shape.info.z, shape, p, pObj, hitTriangle,
                                         st.prevPoint, t, abs(dot(ng, st.dir)), APERTURE_EMITTER_COUNT);
            weight = PowerHeuristic(st.prevPdf, lightPdf);
        }
        st.radiance += st.throughput * mat.emission.rgb * weight;
        return false;
    }
    if (st.bounce >= pc.params.y) return false;

    vec3 wo = -st.dir;
    vec3 n = dot(wo, ng) >= 0.0 ? ns : -ns;  // shading normal on the side of wo
    vec4 u = SampleSurface(st.rng, st.bounce);     // [sampler] x sub-lobe, yz direction, w lobe
    vec4 uLight = SampleLight(st.rng, st.bounce);  // [sampler] x emitter, y part, zw point
    if (kHasMirror && u.w < mat.diffuse.a) {
        // Mirror, tinted by SPECRGB.
        st.dir = reflect(st.dir, n);
        st.throughput *= mat.specular.rgb;
        st.prevSpecular = true;
    } else if (kHasDielectric && u.w < mat.specular.a) {
        // Smooth dielectric: reflect with the Fresnel probability, else refract.
        bool entering = dot(wo, ng) > 0.0;
        float eta = entering ? mat.emission.a : 1.0 / mat.emission.a;
        float cosI = dot(wo, n);
        float fresnel = FresnelDielectric(cosI, eta);
        if (u.x < fresnel) {
            st.dir = reflect(st.dir, n);
        } else {
            st.dir = refract(st.dir, n, 1.0 / eta);
            st.throughput /= eta * eta;  // radiance is compressed into the denser medium
            st.medium = kHasMedium && entering && HasMedium(mat) ? shape.info.y : kNoMedium;
        }
        st.prevSpecular = true;
    } else {
        // Next-event estimation towards one emitter (with full weight in the direct
        // integrator, which never counts emitters hit by BSDF samples after this vertex).
        bool directOnly = pc.mode.x == kIntegratorDirect;
        uint emitterCount = APERTURE_EMITTER_COUNT;
        if (emitterCount > 0u) {
            uint lightEmitter;  // [light-sampling] the emitter choice and the point on it
            EmitterSample ls = SampleLightFrom((pc.mode.z >> 4u) & 0xfu, uLight, emitterCount, p, lightEmitter);
            vec3 toLight = ls.position - p;
            float dist2 = dot(toLight, toLight);
            float dist = sqrt(dist2);
            vec3 wi = toLight / dist;
            vec3 f = EvalRemainder(mat, n, wo, wi);
            float cosLight = abs(dot(ls.normal, wi));
            // Shading normals must not let light through the geometric surface.
            bool sameSide = dot(wi, ng) * dot(wo, ng) > 0.0;
            if (any(greaterThan(f, vec3(0.0))) && cosLight > 0.0 && sameSide) {
                vec3 o = OffsetOrigin(p, pError, ng, wi);
                rays += 1u;
                // Aim from the offset origin: the direction from p, moved sideways by the
                // offset, would graze past the sample and hit the light's own surface.
                vec3 toSample = ls.position - o;
                float sampleDistance = length(toSample);
                if (!Occluded(o, toSample / sampleDistance, sampleDistance * (1.0 - 1e-4))) {
                    float lightPdf = ls.pdfArea * dist2 / cosLight;
                    float bsdfPdf = PdfRemainder(mat, n, wo, wi);
                    vec3 le = PlacedMaterial(PlacedShape(ls.shape).info.y).emission.rgb;
                    float weight = directOnly ? 1.0 : PowerHeuristic(lightPdf, bsdfPdf);
                    st.radiance += st.throughput * f * dot(n, wi) * le * (weight / lightPdf);
                }
            }
        }
        if (directOnly) return false;
        // Continue the path by sampling the lobe.
        vec3 wi;
        if (!SampleRemainder(mat, n, wo, u.xyz, wi)) return false;
        if (dot(wi, ng) * dot(wo, ng) <= 0.0) return false;  // below the geometric surface
        float pdf = PdfRemainder(mat, n, wo, wi);
        if (pdf <= 0.0) return false;
        st.throughput *= EvalRemainder(mat, n, wo, wi) * (dot(n, wi) / pdf);
        st.dir = wi;
        st.prevPdf = pdf;
        st.prevPoint = p;
        st.prevSpecular = false;
    }
    // [sampler] Its own dimension, except that the independent sampler reuses uLight.x (the
    // emitter choice) as it always did, for bit-identical images (unbiased: lib/sampler.glsl).
    if (!Survives(st.bounce, SampleRouletteAfterSurface(st.rng, st.bounce, uLight.x), st.throughput)) return false;
    st.origin = OffsetOrigin(p, pError, ng, st.dir);
    ++st.bounce;
    return true;
}

// Adds a finished path, sample `sampleIndex` of the pixel, to the pixel's sums. Samples reach
// here in index order either way, so the sums do not depend on regeneration or batch sizes.
void AddSample(PathState st, uint sampleIndex, inout vec4 sum, inout vec4 sumSq, inout uint nonFinite) {
    vec3 l = st.radiance;
    if (pc.mode.y != 0u && sampleIndex % pc.mode.y == 0u) {
        l.y = uintBitsToFloat(0x7fc00000u);  // tests prove the NaN guard below counts
    }
    atomicAdd(sPathLength[st.surfacesHit], 1u);
    if (IsFinite(l)) {
        sum += vec4(l, 1.0);
        sumSq += vec4(l * l, 0.0);
    } else {
        nonFinite += 1u;
    }
}

void main() {
    uint local = gl_LocalInvocationIndex;
    if (local == 0u) {
        sRays = 0u;
        sNonFinite = 0u;
    }
    for (uint i = local; i < kPathLengthBins; i += kWorkgroupSize * kWorkgroupSize) {
        sPathLength[i] = 0u;
    }
    StageGeometry(local);  // --geometry shared; the barrier below covers it
    barrier();

    uvec2 pixel = gl_GlobalInvocationID.xy;
    if (pixel.x < pc.image.x && pixel.y < pc.image.y) {
        uint pixelIndex = pixel.y * pc.image.x + pixel.x;
        vec4 sum = filmSum[pixelIndex];
        vec4 sumSq = filmSumSq[pixelIndex];
        uint rays = 0u;
        uint nonFinite = 0u;
        // [sampler] Sample s of this dispatch is the pixel's sample pc.image.z + s.
        uint samplerKind = pc.mode.z & 0xfu, strataX = pc.mode.z >> 16u;
        if (kRegeneratePaths) {
            uint s = 0u;
            PathState st;
            if (pc.image.w > 0u) {
                st = StartPath(StartSampler(samplerKind, pc.mode.w, strataX, pixelIndex, pc.image.z, pc.params.x), pixel);
            }
            while (s < pc.image.w) {
                if (Bounce(st, rays)) continue;
                AddSample(st, pc.image.z + s, sum, sumSq, nonFinite);
                if (++s < pc.image.w) {
                    st = StartPath(StartSampler(samplerKind, pc.mode.w, strataX, pixelIndex, pc.image.z + s, pc.params.x),
                                   pixel);
                }
            }
        } else {
            for (uint s = 0u; s < pc.image.w; ++s) {
                PathState st = StartPath(
                    StartSampler(samplerKind, pc.mode.w, strataX, pixelIndex, pc.image.z + s, pc.params.x), pixel);
                while (Bounce(st, rays)) {
                }
                AddSample(st, pc.image.z + s, sum, sumSq, nonFinite);
            }
        }
        filmSum[pixelIndex] = sum;
        filmSumSq[pixelIndex] = sumSq;
        atomicAdd(sRays, rays);
        if (nonFinite > 0u) atomicAdd(sNonFinite, nonFinite);
    }
    barrier();
    if (local == 0u) {
        atomicAdd(counters.rays, sRays);
        if (sNonFinite > 0u) atomicAdd(counters.nonFiniteSamples, sNonFinite);
    }
    for (uint i = local; i < kPathLengthBins; i += kWorkgroupSize * kWorkgroupSize) {
        if (sPathLength[i] > 0u) atomicAdd(counters.pathLength[i], sPathLength[i]);
    }
}
