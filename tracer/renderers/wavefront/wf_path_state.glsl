// The megakernel's PathState (lib/path_state.glsl) in the wavefront's structure-of-arrays
// buffers, one entry per path slot:
//   origin     vec4   ray origin, w: solid-angle pdf of the last BSDF sample (MIS)
//   direction  vec4   ray direction, w: distance to the nearest hit (written by extend)
//   throughput vec4   rgb, w: bits 0-15 random-number block, 16-23 bounce, 24 prevSpecular
//   info       uvec4  sample id, medium (kNoMedium), hit shape, hit triangle
//   bary       vec2   hit barycentrics (meshes only)
//   prevPoint  vec4   the last BSDF sample's vertex (MIS), w: the sample's shutter time
// 88 bytes, plus 4 (flag), 8 (two queues) and 4 (free list) of bookkeeping per slot. The
// radiance so far lives in the sample's entry of sampleRadiance (a: surfaces hit at the end),
// the random stream is rebuilt from the sample id and the block.
#ifndef APERTURE_WF_PATH_STATE_GLSL
#define APERTURE_WF_PATH_STATE_GLSL

#include "wf_common.glsl"        // the slot buffers
#include "lib/path_state.glsl"  // PathState
#include "lib/trace.glsl"

uint PackPathBits(uint rngBlock, uint bounce, bool prevSpecular) {
    return (rngBlock & 0xffffu) | (bounce << 16u) | (prevSpecular ? (1u << 24u) : 0u);
}
uint RngBlock(uint bits) { return bits & 0xffffu; }
uint PathBounce(uint bits) { return (bits >> 16u) & 0xffu; }
bool PrevSpecular(uint bits) { return (bits & (1u << 24u)) != 0u; }

// Sets the shutter time (gShutterTime) of the slot's sample, which its rays see the scene at.
void ResumeShutterTime(uint slot) {
    if (kMotionBlur) gShutterTime = pathPrevPoint[slot].w;
}

// The path in `slot`, sample id *k, with the shutter time of its sample.
PathState LoadPath(uint slot, out uint k) {
    vec4 o4 = pathOrigin[slot];
    vec4 d4 = pathDirection[slot];
    vec4 tp4 = pathThroughput[slot];
    uvec4 info = pathInfo[slot];
    vec4 prev = pathPrevPoint[slot];
    uint bits = floatBitsToUint(tp4.w);
    k = info.x;
    PathState st;
    st.origin = o4.xyz;
    st.dir = d4.xyz;
    st.radiance = sampleRadiance[k].rgb;
    st.throughput = tp4.rgb;
    st.prevPdf = o4.w;
    st.prevPoint = prev.xyz;
    st.prevSpecular = PrevSpecular(bits);
    st.prevLight = NoLightFaceDensity();  // not kept: the MIS density is computed again
    st.medium = info.y;
    st.bounce = PathBounce(bits);
    st.surfacesHit = st.bounce;  // what a vertex that ends the path at once leaves
    st.rng = PathSampler(PathRng(k, RngBlock(bits)));  // [sampler] the same, resumed at its block
    if (kMotionBlur) gShutterTime = prev.w;
    return st;
}

// The nearest hit extend found for the slot's ray.
SceneHit LoadHit(uint slot) {
    SceneHit hit;
    hit.t = pathDirection[slot].w;
    hit.shape = pathInfo[slot].z;
    hit.triangle = pathInfo[slot].w;
#ifdef APERTURE_MESHES
    hit.bary = pathBary[slot];
#else
    hit.bary = vec2(0.0);
#endif
    return hit;
}

// Writes what a vertex changes (all but the sample id and the hit); the ray's hit is unknown.
void StorePath(uint slot, PathState st) {
    pathOrigin[slot] = vec4(st.origin, st.prevPdf);
    pathDirection[slot] = vec4(st.dir, kNoHit);
    pathThroughput[slot] = vec4(st.throughput, uintBitsToFloat(PackPathBits(st.rng.rng.w, st.bounce, st.prevSpecular)));
    pathInfo[slot].y = st.medium;
    pathPrevPoint[slot] = vec4(st.prevPoint, gShutterTime);
}

// The sample's radiance so far and, once its path has ended, the surfaces it hit.
void StoreRadiance(uint k, PathState st) {
    sampleRadiance[k] = vec4(st.radiance, uintBitsToFloat(st.surfacesHit));
}

#endif
