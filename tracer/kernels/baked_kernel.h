// Kernels with a small scene compiled in. A loop over shapes read from a buffer ran 4-8 times
// slower on lavapipe and 1.5-1.8 times on the H100 than the same scene written into the
// shader (the ceiling kernel's lesson): with the scene as constants,
// the compiler unrolls the shape loops and folds each transform into the code. So, as
// Mitsuba 3's JIT does, the megakernel's own GLSL (embedded in the binary) is compiled again at
// run time with the scene's arrays as constants, and cached by a hash of the generated source.
#pragma once

#include <volk.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tracer/kernels/kernel_features.h"
#include "tracer/model/gpu_scene.h"
#include "tracer/util/embedded_file.h"

namespace aperture {

/// Largest scene baked in: beyond it the BVH kernel is the better choice, and compile time
/// grows with the unrolled loops.
inline constexpr size_t kMaxBakedShapes = 64;
// Up to this many shapes (materials), the hit's record is picked from the constants by
// selects instead of read from its buffer at a per-lane index (a gather on lavapipe).
inline constexpr size_t kMaxSelectedRecords = 16;

/// Whether the scene can be baked; if not, `why` says what prevents it.
bool CanBake(const GpuSceneData& scene, std::string* why = nullptr);

/// The GLSL that declares the scene's constants (the generated "baked_scene.glsl"), with the
/// hit's records by selects where `choices.recordSelects` and the scene is small enough.
std::string BakedSceneGlsl(const GpuSceneData& scene, const BakeChoices& choices = {});

/// The generated "baked_emitters.glsl" (included by shaders/lib/emitters.glsl): a scene with a
/// single cube or sphere emitter gets its record and its shape's as constants, so that light
/// sampling and the emitter's MIS density fold them into the code; otherwise only a comment.
std::string BakedEmittersGlsl(const GpuSceneData& scene);

/// SPIR-V of the embedded kernel `main` (a path in `sources`, the integrator's own embedded
/// GLSL, as "path_trace.comp" in the megakernel's) with the scene baked in; its #includes come
/// from `sources`, then from the shared path step (shaders/lib/, shaders/shared/). Cached in
/// memory and on disk under $APERTURE_CACHE_DIR (default $XDG_CACHE_HOME/aperture, else
/// ~/.cache/aperture) by a hash of the generated source and of every embedded file it may
/// include; `compileSeconds` gets 0 for a cache hit.
std::vector<uint32_t> BakedKernel(const GpuSceneData& scene, std::span<const EmbeddedFile> sources,
                                  const std::string& main, double* compileSeconds = nullptr,
                                  const BakeChoices& choices = {});

}  // namespace aperture
