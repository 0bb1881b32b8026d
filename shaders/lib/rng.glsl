// Counter-based random numbers: every value is a hash of (pixel, sample index, seed,
// dimension), so an image depends only on the seed, never on batch sizes or thread timing.
#ifndef APERTURE_RNG_GLSL
#define APERTURE_RNG_GLSL

// Jarzynski and Olano 2020, "Hash Functions for GPU Rendering": pcg4d.
uvec4 Pcg4d(uvec4 v) {
    v = v * 1664525u + 1013904223u;
    v.x += v.y * v.w; v.y += v.z * v.x; v.z += v.x * v.y; v.w += v.y * v.z;
    v ^= v >> 16u;
    v.x += v.y * v.w; v.y += v.z * v.x; v.z += v.x * v.y; v.w += v.y * v.z;
    return v;
}

// state = (pixel, sample index, seed, next dimension block); each call consumes one block
// of four dimensions. 24 bits per value keep every result strictly below 1.
vec4 NextRand4(inout uvec4 state) {
    uvec4 h = Pcg4d(state);
    state.w += 1u;
    return vec4(h >> 8u) * (1.0 / 16777216.0);
}

#endif
