// The wavefront renderer's kernels (Pipelines), the buffers of one render (Frame) and the sort
// test hook's copies (CaptureCopy): WavefrontRenderer's private parts, included by
// wavefront_renderer.cpp alone.
#pragma once

#include <algorithm>
#include <array>
#include <cstring>
#include <memory>
#include <numeric>
#include <vector>

#include "tracer/render/scene_buffers.h"
#include "tracer/renderers/wavefront/wavefront_detail.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/compute_pipeline.h"

namespace aperture {

using namespace wavefront_detail;

// The kernels of one PipelineKey: the variant's build, a compaction and a material sort.
struct WavefrontRenderer::Pipelines {
    std::unique_ptr<vk::ComputePipeline> setup, generate, extend, shade, compact, accumulate;
    std::unique_ptr<vk::ComputePipeline> scan[3];  // scan compaction only
    std::unique_ptr<vk::ComputePipeline> sort;     // material sort only

    std::vector<vk::ComputePipeline*> All() {
        std::vector<vk::ComputePipeline*> all = {setup.get(), generate.get(), extend.get(),
                                                 shade.get(), accumulate.get()};
        if (compact)
            all.push_back(compact.get());
        if (sort)
            all.push_back(sort.get());
        for (auto& s : scan) {
            if (s)
                all.push_back(s.get());
        }
        return all;
    }
};

// The buffers of one render: the film, the path state (structure of arrays), the queues and
// the control block, the batch's per-sample radiance, the scan's and the sort's scratch.
struct WavefrontRenderer::Frame {
    Frame(vk::Context& ctx, uint32_t pool, uint64_t maxSamples, uint64_t pixels, bool sorted)
        : sum(Device(ctx, pixels * 16)),
          sumSq(Device(ctx, pixels * 16)),
          counters(Device(ctx, sizeof(gpu::GpuCounters))),
          origin(Device(ctx, VkDeviceSize(pool) * 16)),
          direction(Device(ctx, VkDeviceSize(pool) * 16)),
          throughput(Device(ctx, VkDeviceSize(pool) * 16)),
          info(Device(ctx, VkDeviceSize(pool) * 16)),
          bary(Device(ctx, VkDeviceSize(pool) * 8)),
          prevPoint(Device(ctx, VkDeviceSize(pool) * 16)),
          flags(Device(ctx, VkDeviceSize(pool) * 4)),
          queues(Device(ctx, VkDeviceSize(pool) * 8)),
          freeSlots(Device(ctx, VkDeviceSize(pool) * 4)),
          control(Device(ctx, sizeof(gpu::GpuWfControl), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT)),
          samples(Device(ctx, maxSamples * 16)),
          blockSums(Device(ctx, VkDeviceSize(Groups(pool, gpu::kWfScanGroupSize)) * 4)),
          sortKeys(Device(ctx, sorted ? VkDeviceSize(pool) * 4 : 0)),
          sortedQueue(Device(ctx, sorted ? VkDeviceSize(pool) * 4 : 0)),
          allSlots(AllSlots(ctx, pool)),
          countersHost(ctx, sizeof(gpu::GpuCounters), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       vk::MemoryKind::Readback),
          controlHost(ctx, sizeof(gpu::GpuWfControl), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                      vk::MemoryKind::Readback) {}

    static vk::Buffer Device(vk::Context& ctx, VkDeviceSize bytes, VkBufferUsageFlags extra = 0) {
        return vk::Buffer(
            ctx, std::max<VkDeviceSize>(bytes, 16),
            kStorage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT | extra,
            vk::MemoryKind::Device);
    }
    // Slots 0..pool-1, copied into the free list at the start of each batch.
    static vk::Buffer AllSlots(vk::Context& ctx, uint32_t pool) {
        std::vector<uint32_t> identity(pool);
        std::iota(identity.begin(), identity.end(), 0u);
        return vk::CreateDeviceBuffer(ctx, identity.data(), identity.size() * 4,
                                      VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    }

    // A batch's start: counters cleared, the control block set, every slot free (with a
    // queue) and dead.
    void Reset(VkCommandBuffer cmd, const gpu::GpuWfControl& init, bool compacted,
               uint32_t slots) const {
        vkCmdFillBuffer(cmd, counters.Handle(), 0, VK_WHOLE_SIZE, 0);
        vkCmdUpdateBuffer(cmd, control.Handle(), 0, sizeof(init), &init);
        if (compacted) {
            const VkBufferCopy all{.size = VkDeviceSize(slots) * 4};
            vkCmdCopyBuffer(cmd, allSlots.Handle(), freeSlots.Handle(), 1, &all);
        }
        vkCmdFillBuffer(cmd, flags.Handle(), 0, VK_WHOLE_SIZE, 0);
    }

    // Every kernel's descriptor set: the scene's bindings, then the wavefront's buffers.
    std::array<VkBuffer, gpu::kWfBindingCount> Bindings(const SceneBuffers& scene) const {
        const auto sceneBindings = scene.Bindings(sum.Handle(), sumSq.Handle(), counters.Handle());
        static_assert(std::tuple_size_v<decltype(sceneBindings)> == gpu::kWfBindingFirst);
        std::array<VkBuffer, gpu::kWfBindingCount> all{};
        std::copy(sceneBindings.begin(), sceneBindings.end(), all.begin());
        const vk::Buffer* wavefront[] = {&origin,    &direction, &throughput, &info,       &bary,
                                         &prevPoint, &flags,     &queues,     &freeSlots,  &control,
                                         &samples,   &blockSums, &sortKeys,   &sortedQueue};
        static_assert(std::size(wavefront) == gpu::kWfBindingCount - gpu::kWfBindingFirst);
        for (size_t b = 0; b < std::size(wavefront); ++b)
            all[gpu::kWfBindingFirst + b] = wavefront[b]->Handle();
        return all;
    }

    vk::Buffer sum, sumSq, counters;
    vk::Buffer origin, direction, throughput, info, bary, prevPoint;
    vk::Buffer flags, queues, freeSlots, control, samples, blockSums, sortKeys, sortedQueue;
    vk::Buffer allSlots, countersHost, controlHost;
};

// The test hook's copy (CaptureSort): the queues, the bins and the control block as the sort
// of one iteration of the first batch left them.
struct WavefrontRenderer::CaptureCopy {
    CaptureCopy(vk::Context& ctx, SortCapture* capture, uint32_t pool)
        : capture_(capture), queues_(VkDeviceSize(pool) * 8), control_(3 * queues_) {
        if (!capture_)
            return;
        *capture_ = SortCapture{.iteration = capture_->iteration};
        host_ = std::make_unique<vk::Buffer>(ctx, control_ + sizeof(gpu::GpuWfControl),
                                             VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                             vk::MemoryKind::Readback);
    }

    // After the sort of `iteration`: copies if this is the iteration to capture.
    void Record(VkCommandBuffer cmd, const Frame& frame, uint32_t iteration) {
        if (!capture_ || collected_ || iteration != capture_->iteration)
            return;
        const VkBufferCopy q{.size = queues_}, k{.dstOffset = queues_, .size = queues_ / 2};
        const VkBufferCopy o{.dstOffset = queues_ + queues_ / 2, .size = queues_ / 2};
        const VkBufferCopy c{.dstOffset = control_, .size = sizeof(gpu::GpuWfControl)};
        vkCmdCopyBuffer(cmd, frame.queues.Handle(), host_->Handle(), 1, &q);
        vkCmdCopyBuffer(cmd, frame.sortKeys.Handle(), host_->Handle(), 1, &k);
        vkCmdCopyBuffer(cmd, frame.sortedQueue.Handle(), host_->Handle(), 1, &o);
        vkCmdCopyBuffer(cmd, frame.control.Handle(), host_->Handle(), 1, &c);
        FullBarrier(cmd);
        capture_->captured = true;
    }

    // After the first batch: the copy into the capture, once.
    void Collect(uint32_t pool) {
        if (!capture_ || collected_)
            return;
        collected_ = true;
        if (!capture_->captured)
            return;
        host_->Invalidate();
        const auto* bytes = static_cast<const uint8_t*>(host_->Mapped());
        gpu::GpuWfControl cc;
        std::memcpy(&cc, bytes + control_, sizeof(cc));
        // The kernels' pool size is the batch's slots (queue.w), which may be below pool.
        const uint32_t cur = capture_->iteration & 1u, length = cc.queue[cur], stride = cc.queue.w;
        const auto* words = reinterpret_cast<const uint32_t*>(bytes);
        capture_->queue.assign(words + size_t(cur) * stride, words + size_t(cur) * stride + length);
        capture_->keys.assign(words + 2 * size_t(pool), words + 2 * size_t(pool) + length);
        capture_->sorted.assign(words + 3 * size_t(pool), words + 3 * size_t(pool) + length);
        std::copy(std::begin(cc.sortCount), std::end(cc.sortCount), capture_->counts.begin());
    }

private:
    SortCapture* capture_;
    VkDeviceSize queues_, control_;
    std::unique_ptr<vk::Buffer> host_;
    bool collected_ = false;
};

}  // namespace aperture
