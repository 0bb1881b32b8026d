// The wavefront's choices by name (--compaction, --material-sort): the values are the kernels'
// specialization constants (wf_types.h).
#pragma once

#include <array>
#include <cstdint>

#include "shaders/shared/gpu_types.h"  // before wf_types.h, which builds on it
#include "tracer/renderers/wavefront/wf_types.h"
#include "tracer/util/named_choice.h"

namespace aperture {

inline constexpr std::array<NamedChoice<uint32_t>, gpu::kCompactionCount> kCompactionChoices = {{
    {"none", gpu::kCompactionNone},
    {"atomic", gpu::kCompactionAtomic},
    {"subgroup", gpu::kCompactionSubgroup},
    {"scan", gpu::kCompactionScan},
}};

inline constexpr std::array<NamedChoice<uint32_t>, gpu::kMaterialSortCount> kMaterialSortChoices = {
    {
        {"off", gpu::kMaterialSortOff},
        {"bin", gpu::kMaterialSortBin},
    }};

}  // namespace aperture
