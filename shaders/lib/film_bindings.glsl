// The film's per-pixel sums (sum.rgb radiance, sum.a finite samples; sumSq.rgb squares) and
// the counters the host reads back after each batch (GpuCounters).
#ifndef APERTURE_FILM_BINDINGS_GLSL
#define APERTURE_FILM_BINDINGS_GLSL

layout(std430, binding = kBindingFilmSum) buffer FilmSum { vec4 filmSum[]; };
layout(std430, binding = kBindingFilmSumSq) buffer FilmSumSq { vec4 filmSumSq[]; };
layout(std430, binding = kBindingCounters) buffer Counters { GpuCounters counters; };

#endif
