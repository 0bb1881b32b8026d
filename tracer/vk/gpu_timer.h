// GPU time of a span of commands from two timestamp queries: what benchmarks report, free of
// submit and wait overhead on the host.
#pragma once

#include <volk.h>

#include "tracer/vk/context.h"

namespace aperture::vk {

class GpuTimer {
public:
    explicit GpuTimer(Context& ctx);
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;

    /// False when the queue has no timestamp bits; Seconds() then returns a negative value.
    bool Supported() const { return supported_; }

    /// Record around the span, inside one command buffer.
    void Begin(VkCommandBuffer cmd);
    void End(VkCommandBuffer cmd);

    /// The span's GPU time; call after the command buffer has completed.
    double Seconds() const;

private:
    Context& ctx_;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    bool supported_ = false;
    double period_ = 0.0;  // nanoseconds per tick
    uint64_t mask_ = 0;
};

}  // namespace aperture::vk
