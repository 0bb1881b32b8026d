// What one iteration of the wavefront renderer records, one function a stage
// (WavefrontRenderer::Stages): a private part of WavefrontRenderer, included by
// wavefront_renderer.cpp alone, after wavefront_frame.h.
#pragma once

#include <functional>

#include "tracer/render/stage_timer.h"
#include "tracer/renderers/wavefront/wavefront_frame.h"

namespace aperture {

// What one iteration records, one function a stage, each ending in the barrier the next
// stage waits on and the timestamp that times it. Without compaction every kernel runs
// over the batch's slots; with it, over the queue, by the indirect arguments setup wrote.
struct WavefrontRenderer::Stages {
    Pipelines& pipes;
    const Frame& frame;
    StageTimer& timer;
    gpu::GpuPushConstants& pc;
    uint32_t compaction;
    bool sorted;
    uint32_t slotGroups = 0;  // workgroups over the batch's slots

    bool Compacted() const { return compaction != gpu::kCompactionNone; }

    void Over(VkCommandBuffer cmd, const vk::ComputePipeline& p, VkDeviceSize argsOffset) {
        if (!Compacted()) {
            p.Dispatch(cmd, &pc, slotGroups, 1);
            return;
        }
        // Dispatch with no workgroups binds the pipeline, its set and the push constants.
        p.Dispatch(cmd, &pc, 0, 0);
        vkCmdDispatchIndirect(cmd, frame.control.Handle(), argsOffset);
    }
    void End(VkCommandBuffer cmd, Stage stage) {
        FullBarrier(cmd);
        timer.Mark(cmd, stage);
    }

    // Queue lengths, the slots to regenerate and the indirect arguments, on the GPU.
    void Setup(VkCommandBuffer cmd, uint32_t iteration) {
        pc.samplerMode =
            (pc.samplerMode & ~gpu::kWfQueueBit) | ((iteration & 1u) != 0u ? gpu::kWfQueueBit : 0u);
        pipes.setup->Dispatch(cmd, &pc, 1, 1);
        FullBarrier(cmd);  // timed with generate
    }
    void Generate(VkCommandBuffer cmd) {
        Over(cmd, *pipes.generate, offsetof(gpu::GpuWfControl, generateArgs));
        End(cmd, kGenerate);
    }
    void Extend(VkCommandBuffer cmd) {
        Over(cmd, *pipes.extend, offsetof(gpu::GpuWfControl, pathArgs));
        End(cmd, kExtend);
    }
    void Sort(VkCommandBuffer cmd) {
        Over(cmd, *pipes.sort, offsetof(gpu::GpuWfControl, pathArgs));
        End(cmd, kSort);
    }
    void Shade(VkCommandBuffer cmd) {
        Over(cmd, *pipes.shade, offsetof(gpu::GpuWfControl, pathArgs));
        End(cmd, kShade);
    }
    // The appending variants compact inside shade: nothing to record.
    void Compact(VkCommandBuffer cmd) {
        if (compaction == gpu::kCompactionScan) {
            const VkDeviceSize blocks = offsetof(gpu::GpuWfControl, scanArgs);
            Over(cmd, *pipes.scan[0], blocks);
            FullBarrier(cmd);
            pipes.scan[1]->Dispatch(cmd, &pc, 1, 1);
            FullBarrier(cmd);
            Over(cmd, *pipes.scan[2], blocks);
            End(cmd, kCompact);
        } else if (!Compacted()) {
            pipes.compact->Dispatch(cmd, &pc, slotGroups, 1);
            End(cmd, kCompact);
        }
    }
    // Each sample's radiance into the film sums, in sample order.
    void Accumulate(VkCommandBuffer cmd, int width, int height) {
        pipes.accumulate->Dispatch(cmd, &pc, Groups(uint32_t(width), gpu::kWorkgroupSize),
                                   Groups(uint32_t(height), gpu::kWorkgroupSize));
        End(cmd, kAccumulate);
    }
    void Iteration(VkCommandBuffer cmd, uint32_t iteration,
                   const std::function<void()>& afterSort) {
        Setup(cmd, iteration);
        Generate(cmd);
        Extend(cmd);
        if (sorted) {
            Sort(cmd);
            afterSort();
        }
        Shade(cmd);
        Compact(cmd);
    }
};

}  // namespace aperture
