// GPU time per stage of a pipeline of dispatches (the wavefront's generate, extend, ...): a
// timestamp after each stage of one submit, the difference to the previous one going to the
// stage that ended. Stages are indices below `stages`; Collect adds to seconds[stage].
#pragma once

#include <volk.h>

#include <cstdint>
#include <span>
#include <vector>

#include "tracer/vk/context.h"

namespace aperture {

class StageTimer {
public:
    /// capacity: timestamps one submit may write (Begin's included).
    StageTimer(vk::Context& ctx, uint32_t capacity, uint32_t stages);
    ~StageTimer();
    StageTimer(const StageTimer&) = delete;
    StageTimer& operator=(const StageTimer&) = delete;

    /// At the start of a submit's timed commands.
    void Begin(VkCommandBuffer cmd);
    /// After the barrier that ends `stage`.
    void Mark(VkCommandBuffer cmd, uint32_t stage);
    /// After the submit completed: adds each stage's GPU seconds to seconds[stage].
    void Collect(std::span<double> seconds) const;

private:
    void Write(VkCommandBuffer cmd, uint32_t stage);

    vk::Context& ctx_;
    uint32_t capacity_;
    uint32_t stageCount_;
    bool supported_ = false;
    double period_ = 0.0;  // seconds per tick
    uint64_t mask_ = 0;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    std::vector<uint32_t> stages_;  // the stage each written timestamp ends
};

}  // namespace aperture
