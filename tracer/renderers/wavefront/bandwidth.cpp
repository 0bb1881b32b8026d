#include "tracer/renderers/wavefront/bandwidth.h"

#include <algorithm>
#include <chrono>
#include <cstdint>

#include "shaders/wf_bandwidth_spv.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/compute_pipeline.h"
#include "tracer/vk/gpu_timer.h"

namespace aperture {

double MeasureCopyBandwidth(vk::Context& ctx) {
    const bool cpu = ctx.Info().type == VK_PHYSICAL_DEVICE_TYPE_CPU;
    const VkDeviceSize bytes = VkDeviceSize(cpu ? 16 : 512) << 20;
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    vk::Buffer from(ctx, bytes, usage, vk::MemoryKind::Device),
        to(ctx, bytes, usage, vk::MemoryKind::Device);
    ctx.Submit(
        [&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, from.Handle(), 0, VK_WHOLE_SIZE, 0); });
    vk::ComputePipeline copy(ctx, std::span<const uint32_t>(kWfBandwidthSpv), 2, 4);
    const VkBuffer buffers[] = {from.Handle(), to.Handle()};
    copy.BindBuffers(buffers);
    const uint32_t count = uint32_t(bytes / 16);
    // Enough workgroups to fill any device; each thread strides over the rest.
    const uint32_t groups = std::min<uint32_t>((count + 255) / 256, 65535);
    vk::GpuTimer timer(ctx);
    double best = 0.0;
    for (int round = 0; round < 4; ++round) {
        const auto t0 = std::chrono::steady_clock::now();
        ctx.Submit([&](VkCommandBuffer cmd) {
            timer.Begin(cmd);
            copy.Dispatch(cmd, &count, groups, 1);
            timer.End(cmd);
        });
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double seconds = timer.Supported() ? timer.Seconds() : wall;
        if (round > 0 && seconds > 0.0)
            best = std::max(best, 2.0 * double(count) * 16.0 / seconds);
    }
    return best;
}

}  // namespace aperture
