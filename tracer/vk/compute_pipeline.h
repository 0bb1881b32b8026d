// A compute pipeline whose only resources are storage buffers at bindings 0..N-1 of set 0,
// optionally uniform buffers at N..N+U-1 and more storage buffers after them, and one
// push-constant block: the shape of every Aperture kernel.
#pragma once

#include <volk.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tracer/vk/context.h"

namespace aperture::vk {

/// One statistic the driver reports for a compiled pipeline (e.g. NVIDIA's "Register Count").
struct PipelineStatistic {
    std::string executable;  // the driver's name for the compiled stage
    std::string name;
    double value = 0.0;  // booleans as 0 and 1
};

class ComputePipeline {
public:
    /// specialization: values of the shader's constant_id 0, 1, ... (32-bit each).
    /// uniformBuffers: bindings storageBuffers.. are uniform buffers; trailingStorageBuffers:
    /// storage buffers after those (the wavefront's, after the megakernel's bindings).
    ComputePipeline(Context& ctx, std::span<const uint32_t> spirv, uint32_t storageBuffers,
                    uint32_t pushConstantBytes, std::span<const uint32_t> specialization = {},
                    uint32_t uniformBuffers = 0, uint32_t trailingStorageBuffers = 0);
    ~ComputePipeline();
    ComputePipeline(const ComputePipeline&) = delete;
    ComputePipeline& operator=(const ComputePipeline&) = delete;

    /// Points binding i at buffers[i] (whole range), storage then uniform buffers.
    void BindBuffers(std::span<const VkBuffer> buffers);
    /// Binds pipeline and descriptor set, pushes constants and dispatches.
    void Dispatch(VkCommandBuffer cmd, const void* pushConstants, uint32_t groupsX,
                  uint32_t groupsY) const;

    /// What the driver reports of the compiled pipeline; empty where the device does not
    /// (Context::ReportsPipelineStatistics; lavapipe of Mesa 22.3 does not).
    std::vector<PipelineStatistic> Statistics() const;

private:
    VkDescriptorType DescriptorType(uint32_t binding) const;

    Context& ctx_;
    uint32_t pushConstantBytes_;
    uint32_t storageBuffers_;
    uint32_t uniformBuffers_;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace aperture::vk
