// The names of every enumerated render choice, each list written once beside its enum: the
// options table parses them, the usage text lists them, logs, stats files and EXR headers print
// them, and each value is the one the kernels take (gpu::kSampler*, gpu::kPlacement*, ...).
// Kernel building (tracer/kernels/) gives them their meaning.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "shaders/shared/gpu_types.h"
#include "tracer/util/named_choice.h"

namespace aperture {

enum class GeometryPlacement : uint32_t {
    Storage = gpu::kPlacementStorage,
    Uniform = gpu::kPlacementUniform,
    Shared = gpu::kPlacementShared,
};

inline constexpr std::array<NamedChoice<GeometryPlacement>, 3> kGeometryPlacementChoices = {{
    {"storage", GeometryPlacement::Storage},
    {"uniform", GeometryPlacement::Uniform},
    {"shared", GeometryPlacement::Shared},
}};

/// The names of kGeometryPlacementChoices; ParseGeometryPlacement throws std::invalid_argument.
const char* GeometryPlacementName(GeometryPlacement placement);
GeometryPlacement ParseGeometryPlacement(const std::string& text);

/// How the megakernel is built. Generic: one pipeline for every scene. Specialized: the
/// features the scene does not use compiled out. Baked: specialized, and the scene compiled
/// in as constants where an index is a constant (small scenes without meshes, see
/// baked_kernel.h): the shape loops of both traces (axis-aligned boxes as slab tests) and a
/// single emitter; the hit shape and its material, found at run time, are still read from
/// the buffers. Auto: baked when the scene allows it, else specialized.
enum class KernelChoice { Auto, Generic, Specialized, Baked };

inline constexpr std::array<NamedChoice<KernelChoice>, 4> kKernelChoices = {{
    {"auto", KernelChoice::Auto},
    {"generic", KernelChoice::Generic},
    {"specialized", KernelChoice::Specialized},
    {"baked", KernelChoice::Baked},
}};

/// The names of kKernelChoices; ParseKernelChoice throws std::invalid_argument.
const char* KernelChoiceName(KernelChoice choice);
KernelChoice ParseKernelChoice(const std::string& text);

/// Path regeneration in the megakernel (tracer/renderers/megakernel/path_trace.comp,
/// PathState): a lane whose path ends starts its pixel's next sample at once. Auto: on for GPUs
/// at max depth >= 4, where Russian roulette (from bounce 3) spreads path lengths and a subgroup
/// would idle until its longest path ends (H100, sample scene: +53% samples/s at depth 8, +74% at
/// 16, a tie at 4, but -24% at depth 2, where every path has the same few vertices); off for CPU
/// devices (lavapipe), which execute every branch under a mask and so pay the restart code in
/// every iteration (docs/notes/kernel-builds.md).
enum class RegenerateChoice { Auto, On, Off };

inline constexpr std::array<NamedChoice<RegenerateChoice>, 3> kRegenerateChoices = {{
    {"auto", RegenerateChoice::Auto},
    {"on", RegenerateChoice::On},
    {"off", RegenerateChoice::Off},
}};

/// The names of kRegenerateChoices; ParseRegenerateChoice throws std::invalid_argument.
const char* RegenerateChoiceName(RegenerateChoice choice);
RegenerateChoice ParseRegenerateChoice(const std::string& text);

inline constexpr std::array<NamedChoice<uint32_t>, 3> kSamplerChoices = {{
    {"independent", gpu::kSamplerIndependent},
    {"stratified", gpu::kSamplerStratified},
    {"sobol", gpu::kSamplerSobol},
}};
inline constexpr std::array<NamedChoice<uint32_t>, 3> kLightSamplingChoices = {{
    {"area", gpu::kLightSamplingArea},
    {"solid-angle", gpu::kLightSamplingSolidAngle},
    {"mixed", gpu::kLightSamplingMixed},
}};

/// A name of kSamplerChoices -> gpu::kSampler*; else std::invalid_argument listing them.
uint32_t ParseSampler(const std::string& name);
const char* SamplerName(uint32_t sampler);

/// A name of kLightSamplingChoices -> gpu::kLightSampling*; else std::invalid_argument.
uint32_t ParseLightSampling(const std::string& name);
const char* LightSamplingName(uint32_t lightSampling);

}  // namespace aperture
