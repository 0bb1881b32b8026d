#include "tracer/vk/bandwidth.h"

#include <algorithm>
#include <chrono>

#include "tracer/vk/buffer.h"
#include "tracer/vk/gpu_timer.h"

namespace aperture::vk {

double MeasureCopyBandwidth(Context& ctx, VkDeviceSize bytes) {
    const VkBufferUsageFlags usage =
        VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    Buffer from(ctx, bytes, usage, MemoryKind::Device), to(ctx, bytes, usage, MemoryKind::Device);
    ctx.Submit([&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, from.Handle(), 0, VK_WHOLE_SIZE, 0); });
    GpuTimer timer(ctx);
    double best = 0.0;
    for (int round = 0; round < 4; ++round) {
        const auto t0 = std::chrono::steady_clock::now();
        ctx.Submit([&](VkCommandBuffer cmd) {
            timer.Begin(cmd);
            const VkBufferCopy region{.size = bytes};
            vkCmdCopyBuffer(cmd, from.Handle(), to.Handle(), 1, &region);
            timer.End(cmd);
        });
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double seconds = timer.Supported() ? timer.Seconds() : wall;
        if (round > 0 && seconds > 0.0)
            best = std::max(best, 2.0 * double(bytes) / seconds);
    }
    return best;
}

}  // namespace aperture::vk
