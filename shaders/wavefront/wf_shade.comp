#version 460
// One bounce of every path in the queue, the megakernel's estimator step for step: medium
// free flight, emission with MIS (power heuristic) against the previous BSDF sample,
// next-event estimation with its shadow ray traced inline, mirror / dielectric / remainder
// lobe sampling and Russian roulette from the fourth bounce. The random stream is the
// megakernel's (pixel, sample, seed), resumed at the path's block, so both integrators draw
// the same numbers for the same sample. Radiance goes to the sample's entry of the batch;
// flags[i] says whether the path goes on (compaction reads it).
// Built twice, like the megakernel: with APERTURE_MESHES and without.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

#include "wavefront/wf_common.glsl"
#include "wavefront/wf_trace.glsl"
#include "lib/bsdf.glsl"
#include "lib/emitters.glsl"
#include "lib/medium.glsl"
#include "lib/rng.glsl"
#include "lib/sampling.glsl"

layout(local_size_x = kWfGroupSize) in;

// Constant 0 is kTopIsLeaf (wf_trace.glsl); 1: no compaction.
layout(constant_id = 1) const uint kNoCompaction = 0u;
// 2: kMaterialSort*: with the sort, the queue is sortedQueue (wf_sort.comp); flags[i] then
// belongs to entry i of it, which is where compaction looks.
layout(constant_id = 2) const uint kMaterialSort = 0u;

// Russian roulette from the fourth bounce, as in the megakernel.
bool Survives(uint bounce, float u, inout vec3 throughput) {
    if (bounce < 3u) return true;
    float survive = min(0.95, max(throughput.x, max(throughput.y, throughput.z)));
    if (u >= survive) return false;
    throughput /= survive;
    return true;
}

// Advances the path in `slot` by one vertex; false when it ends. shadowRays: rays traced.
bool ShadePath(uint slot, inout uint shadowRays) {
    vec4 o4 = pathOrigin[slot];
    vec4 d4 = pathDirection[slot];
    vec4 tp4 = pathThroughput[slot];
    uvec4 info = pathInfo[slot];
    vec3 origin = o4.xyz;
    vec3 dir = d4.xyz;
    float t = d4.w;
    vec3 throughput = tp4.rgb;
    uint bits = floatBitsToUint(tp4.w);
    uint k = info.x;
    uint medium = info.y;
    uint shapeIndex = info.z;
    uint hitTriangle = info.w;
#ifdef APERTURE_MESHES
    vec2 hitBary = pathBary[slot];
#else
    vec2 hitBary = vec2(0.0);
#endif
    uint bounce = Bounce(bits);
    bool prevSpecular = PrevSpecular(bits);
    float prevPdf = o4.w;
    uvec4 rng = PathRng(k, RngBlock(bits));
    uint maxDepth = pc.params.y;

    vec3 radiance = vec3(0.0);
    bool added = false;
    bool goesOn = false;
    uint surfacesHit = bounce;  // when the path ends here without a vertex
    do {
        if (medium != kNoMedium) {
            if (t == kNoHit) break;  // slipped out of a closed object: nothing to add
            vec4 um = NextRand4(rng);
            bool scattered = SampleMedium(materials[medium], t, um.xy, throughput, t);
            if (scattered) {
                // Isotropic scattering, no light sample (see path_trace.comp).
                surfacesHit = bounce + 1u;
                if (bounce >= maxDepth || pc.mode.x == kIntegratorDirect) break;
                origin += t * dir;
                dir = SampleUniformSphere(um.zw);
                prevSpecular = true;
                if (!Survives(bounce, NextRand4(rng).x, throughput)) break;
                goesOn = true;
                break;
            }
        }
        if (t == kNoHit) break;
        surfacesHit = bounce + 1u;
        GpuShape shape = shapes[shapeIndex];
        GpuMaterial mat = materials[shape.info.y];
        vec3 pObj, pError;
        vec3 p;
        if (shape.info.x == kShapeMesh) {
            // From the barycentrics, as the megakernel does (o + t d fails on slivers).
            GpuTriangle tri = triangles[hitTriangle];
            p = TriangleHitPoint(shape, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, hitBary, pObj, pError);
        } else {
            p = AnalyticHitPoint(shape, origin, dir, t, pObj, pError);
        }
        vec3 ns;
        vec3 ng = HitNormals(shape, pObj, hitTriangle, hitBary, ns);

        // Emitters shine from both sides and end the path.
        if (shape.info.z != kNoEmitter) {
            float weight = 1.0;
            if (!prevSpecular) {
                GpuEmitter em = emitters[shape.info.z];
                float cosLight = abs(dot(ng, dir));
                // The ray's origin stands in for the last vertex (the path state keeps no
                // more): it differs from it only within the offset, which changes which faces
                // of a box light count as visible only for points on a face's plane.
                float areaPdf = EmitterHitAreaPdf(em, shape, pObj, hitTriangle, origin);
                float lightPdf = em.faceCdf1.w * areaPdf * t * t / max(cosLight, 1e-12);
                weight = PowerHeuristic(prevPdf, lightPdf);
            }
            radiance += throughput * mat.emission.rgb * weight;
            added = true;
            break;
        }
        if (bounce >= maxDepth) break;

        vec3 wo = -dir;
        vec3 n = dot(wo, ng) >= 0.0 ? ns : -ns;
        vec4 u = NextRand4(rng);
        vec4 uLight = NextRand4(rng);
        if (u.w < mat.diffuse.a) {
            dir = reflect(dir, n);
            throughput *= mat.specular.rgb;
            prevSpecular = true;
        } else if (u.w < mat.specular.a) {
            bool entering = dot(wo, ng) > 0.0;
            float eta = entering ? mat.emission.a : 1.0 / mat.emission.a;
            float cosI = dot(wo, n);
            float fresnel = FresnelDielectric(cosI, eta);
            if (u.x < fresnel) {
                dir = reflect(dir, n);
            } else {
                dir = refract(dir, n, 1.0 / eta);
                throughput /= eta * eta;
                medium = entering && HasMedium(mat) ? shape.info.y : kNoMedium;
            }
            prevSpecular = true;
        } else {
            bool directOnly = pc.mode.x == kIntegratorDirect;
            uint emitterCount = pc.params.w;
            if (emitterCount > 0u) {
                EmitterSample ls = SampleEmitter(SelectEmitter(uLight.x, emitterCount), uLight.yzw, p);
                vec3 toLight = ls.position - p;
                float dist2 = dot(toLight, toLight);
                float dist = sqrt(dist2);
                vec3 wi = toLight / dist;
                vec3 f = EvalRemainder(mat, n, wo, wi);
                float cosLight = abs(dot(ls.normal, wi));
                bool sameSide = dot(wi, ng) * dot(wo, ng) > 0.0;
                if (any(greaterThan(f, vec3(0.0))) && cosLight > 0.0 && sameSide) {
                    vec3 o = OffsetOrigin(p, pError, ng, wi);
                    shadowRays += 1u;
                    vec3 toSample = ls.position - o;
                    float sampleDistance = length(toSample);
                    if (!TraceOccluded(o, toSample / sampleDistance, sampleDistance * (1.0 - 1e-4))) {
                        float lightPdf = ls.pdfArea * dist2 / cosLight;
                        float bsdfPdf = PdfRemainder(mat, n, wo, wi);
                        vec3 le = materials[shapes[ls.shape].info.y].emission.rgb;
                        float weight = directOnly ? 1.0 : PowerHeuristic(lightPdf, bsdfPdf);
                        radiance += throughput * f * dot(n, wi) * le * (weight / lightPdf);
                        added = true;
                    }
                }
            }
            if (directOnly) break;
            vec3 wi;
            if (!SampleRemainder(mat, n, wo, u.xyz, wi)) break;
            if (dot(wi, ng) * dot(wo, ng) <= 0.0) break;
            float pdf = PdfRemainder(mat, n, wo, wi);
            if (pdf <= 0.0) break;
            throughput *= EvalRemainder(mat, n, wo, wi) * (dot(n, wi) / pdf);
            dir = wi;
            prevPdf = pdf;
            prevSpecular = false;
        }
        if (!Survives(bounce, uLight.x, throughput)) break;
        origin = OffsetOrigin(p, pError, ng, dir);
        goesOn = true;
    } while (false);

    if (added || !goesOn) {
        vec4 s = sampleRadiance[k];
        if (added) s.rgb += radiance;
        if (!goesOn) s.a = uintBitsToFloat(surfacesHit);
        sampleRadiance[k] = s;
    }
    if (goesOn) {
        pathOrigin[slot] = vec4(origin, prevPdf);
        pathDirection[slot] = vec4(dir, kNoHit);
        pathThroughput[slot] = vec4(throughput, uintBitsToFloat(PackPathBits(rng.w, bounce + 1u, prevSpecular)));
        pathInfo[slot].y = medium;
    }
    return goesOn;
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    bool inFlight;
    uint slot = i;
    if (kNoCompaction != 0u) {
        inFlight = i < PoolSize() && flags[i] != 0u;
    } else {
        inFlight = i < control.queue[CurrentQueue()];
        if (inFlight) {
            slot = kMaterialSort != kMaterialSortOff ? sortedQueue[i] : queues[CurrentQueue() * PoolSize() + i];
        }
    }
    uint shadowRays = 0u;
    if (inFlight) flags[i] = ShadePath(slot, shadowRays) ? 1u : 0u;
    uint n = subgroupAdd(shadowRays);
    if (n > 0u && subgroupElect()) atomicAdd(counters.rays, n);
}
