// Storage buffers with their own memory allocation: the renderer needs a handful, so one
// allocation each is simpler than a sub-allocator and costs nothing measurable.
#pragma once

#include <volk.h>

#include <cstddef>

#include "tracer/vk/context.h"

namespace aperture::vk {

enum class MemoryKind {
    Device,    // device-local, filled and read back through transfers
    Readback,  // host-visible (cached where possible), the target of copies from Device
    Upload,    // host-visible, coherent, a staging source
};

class Buffer {
public:
    Buffer() = default;
    Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryKind kind);
    ~Buffer();
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer Handle() const { return buffer_; }
    VkDeviceSize Size() const { return size_; }
    /// Host pointer for Readback and Upload buffers (persistently mapped); null for Device.
    void* Mapped() const { return mapped_; }
    /// Makes device writes visible to the host for non-coherent readback memory.
    void Invalidate();

private:
    void Release();

    Context* ctx_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
    bool coherent_ = true;
};

/// Device buffer holding a copy of `bytes` (through a staging buffer).
Buffer CreateDeviceBuffer(Context& ctx, const void* data, size_t bytes, VkBufferUsageFlags usage);

/// Copies `bytes` from a device buffer into host memory (through a readback buffer).
void DownloadBuffer(Context& ctx, const Buffer& src, void* dst, size_t bytes);

}  // namespace aperture::vk
