// What wavefront_renderer.cpp and the headers it splits into (wavefront_frame.h,
// wavefront_stages.h) share: the stage indices, the barrier between stages, workgroup counts.
// Included by wavefront_renderer.cpp alone.
#pragma once

#include <volk.h>

#include <cstdint>
#include <span>

#include "shaders/shared/gpu_types.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"
#include "tracer/renderers/wavefront/wf_types.h"

namespace aperture::wavefront_detail {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

enum Stage { kGenerate, kExtend, kSort, kShade, kCompact, kAccumulate, kStages };
static_assert(WavefrontRenderer::kStageNames.size() == kStages);
static_assert(WavefrontRenderer::kSortBins == gpu::kWfSortBins);

template <size_t N>
std::span<const uint32_t> Spirv(const uint32_t (&code)[N]) {
    return {code, N};
}

// Every write so far is visible to every later read: shader, transfer and indirect
// arguments alike. Between all stages: they are few and each depends on the last.
inline void FullBarrier(VkCommandBuffer cmd) {
    const VkMemoryBarrier barrier{
        .sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
        .srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT,
        .dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                         VK_ACCESS_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                         VK_ACCESS_TRANSFER_WRITE_BIT,
    };
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT |
                             VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         0, 1, &barrier, 0, nullptr, 0, nullptr);
}

inline uint32_t Groups(uint64_t n, uint32_t size) {
    return uint32_t((n + size - 1) / size);
}

}  // namespace aperture::wavefront_detail
