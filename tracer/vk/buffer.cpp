#include "tracer/vk/buffer.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "tracer/vk/device_fault.h"
#include "tracer/vk/vk_check.h"

namespace aperture::vk {

namespace {

std::string MiB(VkDeviceSize bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / (1024.0 * 1024.0));
    return text;
}

// Drivers are not required to fail cleanly on a buffer past their limits (some crash or
// corrupt memory), so the limits are checked here, before anything is created.
void CheckBufferLimits(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage) {
    const auto check = [&](uint64_t limit, const char* name) {
        if (limit > 0 && size > limit)
            throw DeviceLimitError("a buffer of " + std::to_string(size) + " bytes (" + MiB(size) +
                                   ") exceeds " + ctx.Info().name + "'s " + name + " of " +
                                   std::to_string(limit) + " bytes (" + MiB(limit) +
                                   "); lower the resolution or simplify the scene");
    };
    if (usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT)
        check(InjectedStorageBufferLimit() > 0  // tests only
                  ? std::min<uint64_t>(ctx.Limits().maxStorageBufferRange,
                                       InjectedStorageBufferLimit())
                  : ctx.Limits().maxStorageBufferRange,
              "maxStorageBufferRange");
    if (usage & VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT)
        check(ctx.Limits().maxUniformBufferRange, "maxUniformBufferRange");
    check(ctx.MaxMemoryAllocationSize(), "maxMemoryAllocationSize");
}

}  // namespace

Buffer::Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryKind kind)
    : ctx_(&ctx), size_(size) {
    CheckBufferLimits(ctx, size, usage);
    const VkBufferCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
        .size = size,
        .usage = usage,
        .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
    };
    VK_CHECK(vkCreateBuffer(ctx.Device(), &info, nullptr, &buffer_));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.Device(), buffer_, &req);

    int type = -1;
    switch (kind) {
        case MemoryKind::Device:
            type = ctx.FindMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
            break;
        case MemoryKind::Readback:
            // Cached memory makes host reads of large films fast; coherent is the fallback.
            type = ctx.FindMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                              VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
            [[fallthrough]];
        case MemoryKind::Upload:
            if (type < 0) {
                type = ctx.FindMemoryType(
                    req.memoryTypeBits,
                    VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
            }
            break;
    }
    if (type < 0) {
        throw std::runtime_error("no suitable Vulkan memory type for a buffer of " +
                                 std::to_string(size) + " bytes");
    }
    const VkMemoryAllocateInfo alloc{
        .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
        .allocationSize = req.size,
        .memoryTypeIndex = uint32_t(type),
    };
    VkResult result = InjectedFault(FaultSite::Alloc);  // tests only
    const bool injected = result != VK_SUCCESS;
    if (!injected)
        result = vkAllocateMemory(ctx.Device(), &alloc, nullptr, &memory_);
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY) {
        vkDestroyBuffer(ctx.Device(), buffer_, nullptr);
        buffer_ = VK_NULL_HANDLE;
        throw DeviceFault("out of memory allocating " + std::to_string(size) + " bytes (" +
                              MiB(size) + ") on " + ctx.Info().name +
                              ": vkAllocateMemory returned " + ResultName(result) +
                              (injected ? " (injected by APERTURE_INJECT_FAULT)" : ""),
                          result);
    }
    VK_CHECK(result);
    VK_CHECK(vkBindBufferMemory(ctx.Device(), buffer_, memory_, 0));
    if (kind != MemoryKind::Device) {
        VK_CHECK(vkMapMemory(ctx.Device(), memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
        // Find out whether the chosen type is coherent (Invalidate() is a no-op if so).
        coherent_ = ctx.FindMemoryType(1u << type, VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) == type;
    }
}

Buffer::~Buffer() {
    Release();
}

Buffer::Buffer(Buffer&& other) noexcept {
    *this = std::move(other);
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        Release();
        ctx_ = std::exchange(other.ctx_, nullptr);
        buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        size_ = std::exchange(other.size_, 0);
        mapped_ = std::exchange(other.mapped_, nullptr);
        coherent_ = other.coherent_;
    }
    return *this;
}

void Buffer::Release() {
    if (ctx_ == nullptr)
        return;
    if (mapped_ != nullptr)
        vkUnmapMemory(ctx_->Device(), memory_);
    vkDestroyBuffer(ctx_->Device(), buffer_, nullptr);
    vkFreeMemory(ctx_->Device(), memory_, nullptr);
    ctx_ = nullptr;
}

void Buffer::Invalidate() {
    if (coherent_ || mapped_ == nullptr)
        return;
    const VkMappedMemoryRange range{
        .sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE,
        .memory = memory_,
        .offset = 0,
        .size = VK_WHOLE_SIZE,
    };
    VK_CHECK(vkInvalidateMappedMemoryRanges(ctx_->Device(), 1, &range));
}

Buffer CreateDeviceBuffer(Context& ctx, const void* data, size_t bytes, VkBufferUsageFlags usage) {
    // Zero-sized storage buffers are invalid; keep one element's worth so bindings stay valid.
    const size_t size = bytes > 0 ? bytes : 16;
    Buffer device(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::Device);
    Buffer staging(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::Upload);
    std::memset(staging.Mapped(), 0, size);
    if (bytes > 0)
        std::memcpy(staging.Mapped(), data, bytes);
    ctx.Submit([&](VkCommandBuffer cmd) {
        const VkBufferCopy region{.size = size};
        vkCmdCopyBuffer(cmd, staging.Handle(), device.Handle(), 1, &region);
    });
    return device;
}

void DownloadBuffer(Context& ctx, const Buffer& src, void* dst, size_t bytes) {
    Buffer readback(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::Readback);
    ctx.Submit([&](VkCommandBuffer cmd) {
        const VkBufferCopy region{.size = bytes};
        vkCmdCopyBuffer(cmd, src.Handle(), readback.Handle(), 1, &region);
    });
    readback.Invalidate();
    std::memcpy(dst, readback.Mapped(), bytes);
}

}  // namespace aperture::vk
