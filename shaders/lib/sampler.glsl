// Where a path's random numbers come from (`aperture render --sampler`). Every random
// decision of a path reads one dimension of the dimension layout below (lib/sampler_layout.glsl
// names them), through the few calls at the bottom of this file; the samplers differ only in
// how a (pixel, sample index, seed, dimension) becomes a number in [0, 1):
// - independent: today's PCG stream (lib/rng.glsl), blocks of four numbers drawn in call
//   order, bit-identical to the images before the sampler existed;
// - stratified: per pixel, each dimension (1D) or dimension pair (2D) is cut into as many
//   strata as the render has samples per pixel, a hash-seeded permutation gives each sample
//   its own stratum, and a jitter places it inside (pbrt-v4's StratifiedSampler, padded);
// - sobol: the first two Sobol dimensions, Owen-scrambled with Burley's hash (Burley 2020,
//   "Practical Hash-based Owen Scrambling", JCGT 9(4)), the sample index shuffled by a
//   nested uniform scramble of its own: each 1D or 2D group of dimensions draws from its own
//   randomised sequence (padding), seeded by a hash of (pixel, dimension, seed), so no two
//   decisions, within a bounce or across bounces, see correlated numbers (pbrt-v4's
//   PaddedSobolSampler with Burley's scrambler).
// Each randomisation is uniform over [0, 1) per dimension and independent across dimension
// groups and pixels, so every estimate stays unbiased; another seed is another independent
// replica (what the statistical tests use, since per-pixel variance is no error measure
// under stratification).
#ifndef APERTURE_SAMPLER_GLSL
#define APERTURE_SAMPLER_GLSL

#include "lib/rng.glsl"
#include "lib/sampler_layout.glsl"

struct Sampler {
    uvec4 rng;      // (pixel index, sample index, seed, next block); independent: its PCG state
    uint kind;      // kSampler* (shared/gpu_types.h)
    uint count;     // stratified: samples per pixel, the strata of each dimension
    uint stratumX;  // stratified 2D: count = stratumX * strata along y
};

// 24 bits: strictly below 1 (as NextRand4).
float UnitFloat(uint x) { return float(x >> 8u) * (1.0 / 16777216.0); }

// Burley 2020, listing 3 (his improved Laine-Karras hash): bit k of the result depends only
// on bits 0..k of x, which makes it an Owen scramble of the bit-reversed value.
uint LaineKarrasPermutation(uint x, uint seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

// Owen scrambling of a fixed-point number in [0, 1) (most significant bit first).
uint NestedUniformScramble(uint x, uint seed) {
    return bitfieldReverse(LaineKarrasPermutation(bitfieldReverse(x), seed));
}

// Sobol's second dimension (primitive polynomial x + 1, direction numbers m = 1, 3, 5, 15,
// ...: v_k = v_{k-1} ^ (v_{k-1} >> 1)), returned bit-reversed (its most significant fraction
// bit in bit 0), the order the Owen scramble below works in; the first dimension is the van der
// Corput sequence, bitfieldReverse(i), which is i itself in that order. The m_k are the rows of
// Pascal's triangle mod 2, so by Lucas' theorem fraction bit a is the XOR of the index bits b
// whose positions are supersets of a's (a & ~b == 0): a superset XOR over the five bits of a
// position, five shift-and-mask steps instead of a loop over the scrambled index's 32 bits
// (which made the sobol sampler 1.9x slower per sample than independent on lavapipe).
// validation/sampler_test.cpp checks that the pair is a (0, m, 2)-net for every 2^m prefix.
uint SobolSecondDimensionReversed(uint i) {
    i ^= (i >> 1u) & 0x55555555u;
    i ^= (i >> 2u) & 0x33333333u;
    i ^= (i >> 4u) & 0x0f0f0f0fu;
    i ^= (i >> 8u) & 0x00ff00ffu;
    i ^= (i >> 16u) & 0x0000ffffu;
    return i;
}

// NestedUniformScramble(x, seed) for an x given bit-reversed (as the Sobol points above are):
// the two reversals of the scramble's input cancel.
uint ScrambleReversed(uint reversedX, uint seed) {
    return bitfieldReverse(LaineKarrasPermutation(reversedX, seed));
}

// Kensler 2013, "Correlated Multi-Jittered Sampling": element i of a permutation of [0, n)
// chosen by p (cycle-walking an invertible hash on the next power of two).
uint PermutationElement(uint i, uint n, uint p) {
    uint w = n - 1u;
    w |= w >> 1u; w |= w >> 2u; w |= w >> 4u; w |= w >> 8u; w |= w >> 16u;
    do {
        i ^= p; i *= 0xe170893du; i ^= p >> 16u; i ^= (i & w) >> 4u;
        i ^= p >> 8u; i *= 0x0929eb3fu; i ^= p >> 23u; i ^= (i & w) >> 1u;
        i *= 1u | p >> 27u; i *= 0x6935fa69u; i ^= (i & w) >> 11u; i *= 0x74dcb303u;
        i ^= (i & w) >> 2u; i *= 0x9e501cc3u; i ^= (i & w) >> 2u; i *= 0xc860a3dfu;
        i &= w; i ^= i >> 5u;
    } while (i >= n);
    return (i + p) % n;
}

// Per (pixel, dimension, seed): the seeds of one dimension group's randomisation. Pcg4d is a
// bijection, and the w entry keeps these inputs apart from the jitter hash's.
uvec4 DimensionSeeds(Sampler s, uint dim) { return Pcg4d(uvec4(s.rng.x, dim, s.rng.z, 0x9e3779b9u)); }

// Per (pixel, sample, dimension, seed): the stratified sampler's jitter.
uvec4 SampleJitter(Sampler s, uint dim) { return Pcg4d(uvec4(s.rng.x, s.rng.y, s.rng.z, dim ^ 0x6a09e667u)); }

// Stratum of this sample among `n` in dimension group `dim`; samples past n (a render longer
// than announced) start another permutation, so each stays uniform.
uint Stratum(Sampler s, uint dim, uint n) {
    uint pass = s.rng.y / n;
    return PermutationElement(s.rng.y % n, n, DimensionSeeds(s, dim).x ^ Pcg4d(uvec4(pass)).x);
}

float SampleDim1(inout Sampler s, uint dim) {
    if (s.kind == kSamplerSobol) {
        uvec4 seeds = DimensionSeeds(s, dim);
        uint index = NestedUniformScramble(s.rng.y, seeds.x);
        return UnitFloat(ScrambleReversed(index, seeds.y));
    }
    if (s.kind == kSamplerStratified) {
        float jitter = UnitFloat(SampleJitter(s, dim).x);
        return min((float(Stratum(s, dim, s.count)) + jitter) / float(s.count), 0.99999994);
    }
    return NextRand4(s.rng).x;  // independent: a dimension the layout gives a block of its own
}

vec2 SampleDim2(inout Sampler s, uint dim) {
    if (s.kind == kSamplerSobol) {
        uvec4 seeds = DimensionSeeds(s, dim);
        uint index = NestedUniformScramble(s.rng.y, seeds.x);
        return vec2(UnitFloat(ScrambleReversed(index, seeds.y)),
                    UnitFloat(ScrambleReversed(SobolSecondDimensionReversed(index), seeds.z)));
    }
    if (s.kind == kSamplerStratified) {
        uint stratum = Stratum(s, dim, s.count);
        uint ny = s.count / s.stratumX;
        vec2 jitter = vec2(UnitFloat(SampleJitter(s, dim).x), UnitFloat(SampleJitter(s, dim).y));
        vec2 cell = vec2(float(stratum % s.stratumX), float(stratum / s.stratumX));
        return min((cell + jitter) / vec2(float(s.stratumX), float(ny)), vec2(0.99999994));
    }
    return NextRand4(s.rng).xy;
}

// The sample's numbers for one dimension of the layout. `sampleIndex` is global (chunks of a
// multi-device render and batches share it), so an image depends only on the seed.
Sampler StartSampler(uint kind, uint count, uint stratumX, uint pixelIndex, uint sampleIndex, uint seed) {
    Sampler s;
    s.rng = uvec4(pixelIndex, sampleIndex, seed, 0u);
    s.kind = kind;
    s.count = max(count, 1u);
    s.stratumX = clamp(stratumX, 1u, s.count);
    return s;
}

// ---- The calls a path makes. Each returns a vec4 laid out as the megakernel always read its
// blocks, so the independent sampler draws exactly the blocks it drew before, in the same
// order; the others read the named dimensions of this bounce.

// x, y: point in the pixel; z, w: point on the lens.
vec4 SampleCamera(inout Sampler s) {
    if (s.kind == kSamplerIndependent) return NextRand4(s.rng);
    return vec4(SampleDim2(s, kDimFilm), SampleDim2(s, kDimLens));
}

// Motion blur's shutter time: independent: a block far past any a path consumes, as before.
float SampleShutterTime(Sampler s) {
    if (s.kind == kSamplerIndependent) {
        uvec4 r = s.rng;
        r.w = 0xfffffff0u;
        return NextRand4(r).x;
    }
    return SampleDim1(s, kDimTime);
}

// x: sub-lobe choice (Fresnel reflect or refract; Phong or diffuse), y, z: direction in the
// lobe, w: lobe choice (mirror, dielectric or the remainder).
vec4 SampleSurface(inout Sampler s, uint bounce) {
    if (s.kind == kSamplerIndependent) return NextRand4(s.rng);
    uint d = BounceDim(bounce);
    return vec4(SampleDim1(s, d + kDimSubLobe), SampleDim2(s, d + kDimBsdf), SampleDim1(s, d + kDimLobe));
}

// x: emitter choice, y: part of the emitter (cube face, mesh triangle), z, w: point on it.
vec4 SampleLight(inout Sampler s, uint bounce) {
    if (s.kind == kSamplerIndependent) return NextRand4(s.rng);
    uint d = BounceDim(bounce);
    return vec4(SampleDim1(s, d + kDimLightChoice), SampleDim1(s, d + kDimLightPart),
                SampleDim2(s, d + kDimLightPoint));
}

// x: colour channel of the free flight, y: its distance, z, w: scattered direction.
vec4 SampleFreeFlight(inout Sampler s, uint bounce) {
    if (s.kind == kSamplerIndependent) return NextRand4(s.rng);
    uint d = BounceDim(bounce);
    return vec4(SampleDim1(s, d + kDimMediumChannel), SampleDim1(s, d + kDimMediumDistance),
                SampleDim2(s, d + kDimMediumDirection));
}

// Russian roulette after a medium scattering event: independent: a fresh block, as before.
float SampleRouletteAfterScatter(inout Sampler s, uint bounce) {
    if (s.kind == kSamplerIndependent) return NextRand4(s.rng).x;
    return SampleDim1(s, BounceDim(bounce) + kDimRoulette);
}

// Russian roulette after a surface: a dimension of its own. The independent sampler keeps
// its old reuse of the emitter choice (`lightChoice`, SampleLight().x) so that its images
// stay bit-identical; that reuse is unbiased there (the path after this vertex never sees the
// number, and the expectation of a sum is the sum of the expectations).
float SampleRouletteAfterSurface(Sampler s, uint bounce, float lightChoice) {
    if (s.kind == kSamplerIndependent) return lightChoice;
    return SampleDim1(s, BounceDim(bounce) + kDimRoulette);
}

#endif
