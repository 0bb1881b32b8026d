// One vertex of a camera path, the estimator both integrators run: unidirectional path
// tracing with next-event estimation on emissive shapes and MIS (power heuristic) between
// light and BSDF sampling, against the previous vertex; homogeneous media inside dielectrics;
// Russian roulette after 3 bounces. The megakernel calls PathVertex after each Trace of its
// loop, the wavefront's shade kernel once per path and iteration on the hit extend found.
#ifndef APERTURE_PATH_VERTEX_GLSL
#define APERTURE_PATH_VERTEX_GLSL

#include "lib/scene.glsl"  // the buffers, push constants and SceneShape it reads

#include "lib/features.glsl"
#include "lib/bsdf.glsl"
#include "lib/emitters.glsl"
#include "lib/light_sampling.glsl"  // [light-sampling] --light-sampling area|solid-angle
#include "lib/intersect.glsl"
#include "lib/medium.glsl"
#include "lib/path_state.glsl"
#include "lib/rng.glsl"
#include "lib/sampling.glsl"
#include "lib/trace.glsl"

// Russian roulette from the fourth bounce: unbiased, keeps deep paths only in proportion
// to their weight. False when the path ends.
bool Survives(uint bounce, float u, inout vec3 throughput) {
    if (bounce < 3u) return true;
    float survive = min(0.95, max(throughput.x, max(throughput.y, throughput.z)));
    if (u >= survive) return false;
    throughput /= survive;
    return true;
}

// Advances the path by the vertex at `hit`, the nearest hit of its ray (st.origin, st.dir);
// false when the path has ended (its estimate is then st.radiance). rays: shadow rays traced.
bool PathVertex(inout PathState st, SceneHit hit, inout uint rays) {
    float t = hit.t;
    uint shapeIndex = hit.shape;
    uint hitTriangle = hit.triangle;
    vec2 hitBary = hit.bary;
    bool scattered = false;
    if (kHasMedium && st.medium != kNoMedium) {
        if (t == kNoHit) return false;  // slipped out of a closed object: nothing to add
        vec4 um = SampleFreeFlight(st.rng, st.bounce);  // [sampler] channel, distance, direction
        scattered = SampleMedium(PlacedMaterial(st.medium), t, um.xy, st.throughput, t);
        if (scattered) {
            // Isotropic scattering. No light sample here: every emitter lies beyond the
            // object's smooth (delta) boundary, so only the continued path can reach one.
            st.surfacesHit = st.bounce + 1u;
            if (st.bounce >= pc.maxDepth || pc.integrator == kIntegratorDirect) return false;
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
#ifdef APERTURE_BAKED_SHAPE_RECORDS  // by selects of the baked constants, not a gather (perf)
    GpuShape shape = kMotionBlur ? SceneShape(shapeIndex) : BakedShapeAt(shapeIndex);
#else
    GpuShape shape = SceneShape(shapeIndex);  // at the shutter time with motion blur
#endif
#ifdef APERTURE_BAKED_MATERIAL_RECORDS
    GpuMaterial mat = BakedMaterialAt(shape.info.y);
#else
    GpuMaterial mat = PlacedMaterial(shape.info.y);
#endif
    vec3 pObj, pError;
    vec3 p;
#ifdef APERTURE_MESHES  // without meshes, lavapipe would still run the masked branch (perf)
    if (shape.info.x == kShapeMesh) {
        // Triangles: from the barycentrics, not o + t d: on slivers t is off by up to
        // 0.4% and o + t d can land on the wrong side (validation/stress, re-intersection).
        GpuTriangle tri = triangles[hitTriangle];
        p = TriangleHitPoint(shape, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, hitBary, pObj, pError);
    } else
#endif
    {
        p = AnalyticHitPoint(shape, st.origin, st.dir, t, pObj, pError);
    }
    vec3 ns;  // shading normal, on the side of ng
    vec3 ng = HitNormals(shape, pObj, hitTriangle, hitBary, ns);

    // Emitters shine from both sides and end the path.
    if (shape.info.z != kNoEmitter) {
        float weight = 1.0;
        if (!st.prevSpecular) {
            // [light-sampling] The density NEE from prevPoint gives this hit (same strategy).
            float lightPdf = LightHitPdf(LightSamplingMode(), shape.info.z, shape, p, pObj, hitTriangle,
                                         st.prevPoint, t, abs(dot(ng, st.dir)), APERTURE_EMITTER_COUNT,
                                         st.prevLight);
            weight = PowerHeuristic(st.prevPdf, lightPdf);
        }
        st.radiance += st.throughput * mat.emission.rgb * weight;
        return false;
    }
    if (st.bounce >= pc.maxDepth) return false;

    vec3 wo = -st.dir;
    vec3 n = dot(wo, ng) >= 0.0 ? ns : -ns;  // shading normal on the side of wo
    vec4 u = SampleSurface(st.rng, st.bounce);     // [sampler] x sub-lobe, yz direction, w lobe
    vec4 uLight = SampleLight(st.rng, st.bounce);  // [sampler] x emitter, y part, zw point
    vec3 diffuseOrigin;       // the lobe's branch: the offset origin it shares with NEE
    bool leftByLobe = false;  // else a mirror or glass: the origin is offset after the branch
    if (kHasMirror && u.w < MirrorProbability(mat)) {
        // Mirror, tinted by SPECRGB.
        st.dir = reflect(st.dir, n);
        st.throughput *= mat.specular.rgb;
        st.prevSpecular = true;
    } else if (kHasDielectric && u.w < MirrorOrDielectricProbability(mat)) {
        // Smooth dielectric: reflect with the Fresnel probability, else refract.
        bool entering = dot(wo, ng) > 0.0;
        float eta = entering ? IndexOfRefraction(mat) : 1.0 / IndexOfRefraction(mat);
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
        // The continuation is sampled first (from u alone), so that one offset origin serves
        // it and the shadow ray: both leave on wo's side (checked below), and lavapipe runs
        // every OffsetOrigin call under a mask, taken or not (docs/notes/ceiling.md).
        vec3 wiNext;
        bool continues = SampleRemainder(mat, n, wo, u.xyz, wiNext) && dot(wiNext, ng) * dot(wo, ng) > 0.0;
        float pdfNext = continues ? PdfRemainder(mat, n, wo, wiNext) : 0.0;
        vec3 o = OffsetOrigin(p, pError, ng, wo);
        // Next-event estimation towards one emitter (with full weight in the direct
        // integrator, which never counts emitters hit by BSDF samples after this vertex).
        bool directOnly = pc.integrator == kIntegratorDirect;
        uint emitterCount = APERTURE_EMITTER_COUNT;
        LightFaceDensity lightReuse = NoLightFaceDensity();  // [light-sampling] for the next hit's MIS
        if (emitterCount > 0u) {
            uint lightEmitter;  // [light-sampling] the emitter choice and the point on it
            EmitterSample ls = SampleLightFrom(LightSamplingMode(), uLight, emitterCount, p, lightEmitter, lightReuse);
            vec3 toLight = ls.position - p;
            float dist2 = dot(toLight, toLight);
            float dist = sqrt(dist2);
            vec3 wi = toLight / dist;
            vec3 f = EvalRemainder(mat, n, wo, wi);
            float cosLight = abs(dot(ls.normal, wi));
            // Shading normals must not let light through the geometric surface.
            bool sameSide = dot(wi, ng) * dot(wo, ng) > 0.0;
            if (any(greaterThan(f, vec3(0.0))) && cosLight > 0.0 && sameSide) {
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
        // Continue the path by the lobe's sample.
        if (!continues || pdfNext <= 0.0) return false;
        st.throughput *= EvalRemainder(mat, n, wo, wiNext) * (dot(n, wiNext) / pdfNext);
        st.dir = wiNext;
        st.prevPdf = pdfNext;
        st.prevPoint = p;
        st.prevLight = KeptLightFaceDensity(lightReuse);
        st.prevSpecular = false;
        diffuseOrigin = o;
        leftByLobe = true;
    }
    // [sampler] Its own dimension, except that the independent sampler reuses uLight.x (the
    // emitter choice) as it always did, for bit-identical images (unbiased: lib/sampler.glsl).
    if (!Survives(st.bounce, SampleRouletteAfterSurface(st.rng, st.bounce, uLight.x), st.throughput)) return false;
    // Without mirrors and glass leftByLobe folds to true and the second offset drops out.
    st.origin = leftByLobe ? diffuseOrigin : OffsetOrigin(p, pError, ng, st.dir);
    ++st.bounce;
    return true;
}

#endif
