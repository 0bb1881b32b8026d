// Structs and constants shared by the C++ host and the GLSL shaders. Every struct is made of
// vec4/uvec4 members only, so std430 (GLSL) and the C++ layout agree without scalar layout;
// the static_asserts at the bottom check it on the C++ side.
#ifndef APERTURE_GPU_TYPES_H
#define APERTURE_GPU_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace aperture::gpu {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using uint = uint32_t;
#define APERTURE_CONST constexpr uint32_t
#else
#define APERTURE_CONST const uint
#endif

// Descriptor bindings of the path-tracing pipeline (set 0).
APERTURE_CONST kBindingShapes = 0;
APERTURE_CONST kBindingMaterials = 1;
APERTURE_CONST kBindingEmitters = 2;
APERTURE_CONST kBindingFilmSum = 3;
APERTURE_CONST kBindingFilmSumSq = 4;
APERTURE_CONST kBindingCounters = 5;
// Triangle meshes and the top-level BVH (tracer/model/mesh_upload.h, shaders/lib/bvh.glsl).
APERTURE_CONST kBindingTopNodes = 6;          // GpuBvhNode: the frame's BVH over all shapes
APERTURE_CONST kBindingTopShapes = 7;         // uint: shape index of each top-level leaf slot
APERTURE_CONST kBindingMeshNodes = 8;         // GpuBvhNode: every mesh's BVH, object space
APERTURE_CONST kBindingTriangles = 9;         // GpuTriangle, in mesh-BVH leaf order
APERTURE_CONST kBindingTriangleNormals = 10;  // GpuTriangleNormals, indexed by GpuTriangle
APERTURE_CONST kBindingEmitterCdf = 11;       // float: per emissive mesh, CDF over its triangles
// Motion blur (shaders/lib/motion.glsl): read only by the kernel specialised with kMotionBlur.
APERTURE_CONST kBindingShapeMotion = 12;   // GpuShapeMotion, one per shape (a dummy when off)
APERTURE_CONST kBindingCameraMotion = 13;  // GpuCameraMotion (a dummy when off)
APERTURE_CONST kBindingCount = 14;         // storage buffers 0..13
// --geometry uniform (shaders/lib/placement.glsl): uniform buffers after the storage ones.
APERTURE_CONST kBindingShapesUniform = 14;     // GpuShape[kMaxUniformShapes]
APERTURE_CONST kBindingMaterialsUniform = 15;  // GpuMaterial[kMaxUniformMaterials]
APERTURE_CONST kUniformBindingCount = 2;
// The megakernel's one storage buffer after the uniform ones: uint per pixel, the sample index
// its samples end at under --adaptive (tracer/renderers/megakernel/adaptive_sampling.h); bound
// to a dummy otherwise. The wavefront's own bindings start at the same number: it has no
// adaptive sampling, and the two never share a pipeline.
APERTURE_CONST kBindingSampleEnd = kBindingCount + kUniformBindingCount;
APERTURE_CONST kBvhStackSize =
    40;  // traversal stack entries; the builder's depth cap (kBvhMaxDepth)

APERTURE_CONST kWorkgroupSize = 8;                    // 8x8 threads per workgroup, one pixel each
APERTURE_CONST kMaxDepthLimit = 64;                   // --max-depth may not exceed this
APERTURE_CONST kPathLengthBins = kMaxDepthLimit + 2;  // histogram of surfaces hit per path

// Where the megakernel reads shape records and materials (specialization constant 11,
// tracer/kernels/geometry_placement.h). The uniform arrays have fixed sizes (a block's array
// needs one); each must fit the 64 KiB that maxUniformBufferRange usually is (checked at run
// time): 448 x 144 B = 63 KiB, 512 x 96 B = 48 KiB.
APERTURE_CONST kPlacementStorage = 0;
APERTURE_CONST kPlacementUniform = 1;
APERTURE_CONST kPlacementShared = 2;
APERTURE_CONST kMaxUniformShapes = 448;
APERTURE_CONST kMaxUniformMaterials = 512;

APERTURE_CONST kShapeCube = 0;
APERTURE_CONST kShapeSphere = 1;
APERTURE_CONST kShapeMesh = 2;  // a mesh instance: transforms as cubes and spheres do
APERTURE_CONST kNoEmitter = 0xffffffffu;

// Integrators. Direct: emitters seen directly or through chains of mirror and glass, plus
// next-event estimation at the first diffuse or glossy vertex, where the path ends (what
// POV-Ray computes without radiosity).
APERTURE_CONST kIntegratorPath = 0;
APERTURE_CONST kIntegratorDirect = 1;

// Samplers and light sampling (--sampler, --light-sampling; shaders/lib/sampler.glsl and
// lib/light_sampling.glsl): the kernels take them as specialization constants
// (kSpecSampler, kSpecLightSampling); PackSamplerMode also records them in samplerMode.
APERTURE_CONST kSamplerIndependent = 0;  // today's PCG stream (the default)
APERTURE_CONST kSamplerStratified = 1;   // per-pixel jittered strata, padded per dimension
APERTURE_CONST kSamplerSobol = 2;        // Owen-scrambled Sobol (Burley 2020), padded
APERTURE_CONST kLightSamplingArea = 0;   // uniform by area, emitters by power (the default)
APERTURE_CONST kLightSamplingSolidAngle =
    1;                                   // cones, spherical rectangles, emitters by contribution
APERTURE_CONST kLightSamplingMixed = 2;  // spheres by their cone, the rest by area, by power
APERTURE_CONST kLightSamplingCount = 3;

// One cube or sphere. Rows of the affine maps (x' = dot(row, vec4(p, 1))).
struct GpuShape {
    vec4 toObject[3];  // world -> object
    vec4 toWorld[3];   // object -> world
    uvec4 info;        // x: kShape*, y: material index, z: emitter index or kNoEmitter,
                       // w: mesh: root of its BVH in the mesh nodes, else 0
    // An axis-aligned cube thick against the float spacing of its position (BuildGpuScene)
    // is tested as a world slab with the ray's shared reciprocal (lib/intersect.glsl):
    // worldLo.w = 1 then, and xyz are its world bounds; else worldLo.w = 0.
    vec4 worldLo;
    vec4 worldHi;  // xyz: world bounds' maximum, w: 0
};

// Motion blur: a shape's TRS at shutter open (index 0, frame F) and close (1, frame F + 1),
// each component interpolated linearly and composed as T * Rx * Ry * Rz * S in the shader.
struct GpuShapeMotion {
    vec4 translate[2];  // xyz: TRANSLATE minus GpuSceneData::origin; [0].w: 1 = moves, 0 = use
                        // GpuShape
    vec4 rotate[2];     // xyz: ROTAT in radians
    vec4 scale[2];      // xyz: SCALE
};

// Motion blur: the camera keyframes at shutter open and close (eye shifted by the origin).
struct GpuCameraMotion {
    vec4 eye[2];   // xyz: EYE, w: focus distance (DOF, 0 = pinhole)
    vec4 view[2];  // xyz: VIEW (its length places the image plane), w: lens radius
    vec4 up[2];    // xyz: UP, [0].w: 1 = the camera moves, 0 = use the push constants
};

// A BVH node (tracer/scene/bvh.h). Integer fields travel as float bits (floatBitsToUint),
// which keeps the node at 32 bytes; they stay below 2^31, so no bit pattern is a NaN.
// count == 0: interior, children at offset and offset + 1; else a leaf of `count`
// primitives from `offset` (top level: into the top-level shape list; mesh: triangles).
struct GpuBvhNode {
    vec4 lo;  // xyz: bounds minimum, w: offset (uint bits)
    vec4 hi;  // xyz: bounds maximum, w: count (uint bits)
};

// One triangle in its mesh's object space.
struct GpuTriangle {
    vec4 v0;  // xyz, w: 1 + index into the triangle normals (uint bits), 0 = geometric normal
    vec4 v1;  // xyz, w: 0
    vec4 v2;  // xyz, w: 0
};

// Shading normals of one triangle's corners (object space, from the OBJ file's vn lines).
struct GpuTriangleNormals {
    vec4 n0;
    vec4 n1;
    vec4 n2;
};

// A material after the host has resolved the format's probabilities and albedos.
struct GpuMaterial {
    vec4 diffuse;   // rgb: diffuse albedo (scaled for energy conservation), a: P(mirror)
    vec4 specular;  // rgb: SPECRGB (mirror tint), a: P(mirror) + P(dielectric)
    vec4 phong;     // rgb: Phong albedo (scaled), a: Phong exponent (0 = no lobe)
    vec4 emission;  // rgb: emitted radiance RGB * EMITTANCE, a: REFRIOR
    vec4 lobe;      // x: P(Phong | remainder lobe), yzw: unused
    vec4 medium;    // inside, entered by refraction: rgb: sigma_a (ABSCOEFF), a: sigma_s
                    // (RSCTCOEFF when SCATTER = 1, else 0); all 0 = no medium
};

// An emissive shape for next-event estimation.
struct GpuEmitter {
    uvec4 info;      // x: shape index, y: kShape*, mesh: z first triangle, w triangle count
    vec4 faceCdf0;   // cube: cumulative world areas of faces 0..3 (normalised);
                     // mesh: x = first entry of its triangle CDF (uint bits)
    vec4 faceCdf1;   // cube: faces 4..5 in xy; z: total world area; w: P(select)
    vec4 selectCdf;  // x: cumulative selection probability up to and including this one;
                     // y: luminance of the emitted radiance, z: world surface area (the
                     // weights of --light-sampling solid-angle, lib/light_sampling.glsl)
};

// Named reads of the packed fields above, for the shaders and the host alike (a field that
// carries a probability under a colour's name is read by what it means, never by .a or .w).
#ifdef __cplusplus
#define APERTURE_IN(T) const T&
#define APERTURE_FN inline
#else
#define APERTURE_IN(T) T
#define APERTURE_FN
#endif
APERTURE_FN float MirrorProbability(APERTURE_IN(GpuMaterial) m) {
    return m.diffuse.a;
}
// P(mirror) + P(dielectric): u < this and not below P(mirror) picks the dielectric.
APERTURE_FN float MirrorOrDielectricProbability(APERTURE_IN(GpuMaterial) m) {
    return m.specular.a;
}
APERTURE_FN float IndexOfRefraction(APERTURE_IN(GpuMaterial) m) {
    return m.emission.a;
}
APERTURE_FN float PhongExponent(APERTURE_IN(GpuMaterial) m) {
    return m.phong.a;
}  // 0: no lobe
APERTURE_FN float PhongLobeProbability(APERTURE_IN(GpuMaterial) m) {
    return m.lobe.x;
}  // of the remainder
APERTURE_FN float SelectionProbability(APERTURE_IN(GpuEmitter) em) {
    return em.faceCdf1.w;
}
#undef APERTURE_IN
#undef APERTURE_FN

// Counters written by the shader with atomics, read back by the host after each batch.
struct GpuCounters {
    uint rays;              // extension + shadow rays traced
    uint nonFiniteSamples;  // samples dropped because a channel was NaN or Inf
    uint pad0;
    uint pad1;
    // pathLength[k]: paths that hit k surfaces before they ended (k = 0: the camera ray
    // escaped). Paths alive at bounce b = sum of pathLength[k] for k > b.
    uint pathLength[kPathLengthBins];
};

// Per-dispatch parameters (push constants, 128 bytes at most).
struct GpuPushConstants {
    vec4 eye;      // xyz: eye, w: |VIEW|
    vec4 forward;  // xyz: forward, w: tan(half fov x)
    vec4 right;    // xyz: right, w: tan(half fov y)
    vec4 up;       // xyz: up, w: lens radius (0 = pinhole)
    uint width;
    uint height;
    uint firstSample;  // the sample index (the RNG stream) of this dispatch's first sample
    uint sampleCount;  // samples per pixel this dispatch
    uint seed;
    uint maxDepth;
    uint shapeCount;
    uint emitterCount;
    float focusDistance;
    float unused0, unused1, unused2;  // keep the next four on a 16-byte boundary, as std430 does
    uint integrator;                  // kIntegrator*
    uint unused3;
    // bits 0-3 kSampler*, 4-7 kLightSampling* (a record: the kernels read the specialization
    // constants), 8: the wavefront's current queue (kWfQueueBit of
    // tracer/renderers/wavefront/wf_types.h), 16-31 stratified strata along x
    uint samplerMode;
    uint strataSamples;  // the stratified sampler's samples per pixel
};

#ifdef __cplusplus
static_assert(sizeof(GpuShape) == 144);
static_assert(sizeof(GpuMaterial) == 96);
static_assert(sizeof(GpuShapeMotion) == 96);
static_assert(sizeof(GpuCameraMotion) == 96);
static_assert(sizeof(GpuEmitter) == 64);
static_assert(sizeof(GpuBvhNode) == 32);
static_assert(sizeof(GpuTriangle) == 48);
static_assert(sizeof(GpuTriangleNormals) == 48);
static_assert(sizeof(GpuPushConstants) == 128);  // the guaranteed push-constant minimum
static_assert(sizeof(GpuCounters) == 16 + 4 * kPathLengthBins);
static_assert(kMaxUniformShapes * sizeof(GpuShape) <= 65536);
static_assert(kMaxUniformMaterials * sizeof(GpuMaterial) <= 65536);
}  // namespace aperture::gpu
#undef APERTURE_CONST
#endif

#endif  // APERTURE_GPU_TYPES_H
