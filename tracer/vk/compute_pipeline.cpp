#include "tracer/vk/compute_pipeline.h"

#include "tracer/vk/vk_check.h"

namespace aperture::vk {

ComputePipeline::ComputePipeline(Context& ctx, std::span<const uint32_t> spirv,
                                 uint32_t storageBuffers, uint32_t pushConstantBytes,
                                 std::span<const uint32_t> specialization, uint32_t uniformBuffers,
                                 uint32_t trailingStorageBuffers)
    : ctx_(ctx),
      pushConstantBytes_(pushConstantBytes),
      storageBuffers_(storageBuffers),
      uniformBuffers_(uniformBuffers) {
    VkDevice device = ctx.Device();
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t i = 0; i < storageBuffers + uniformBuffers + trailingStorageBuffers; ++i) {
        bindings.push_back({
            .binding = i,
            .descriptorType = DescriptorType(i),
            .descriptorCount = 1,
            .stageFlags = VK_SHADER_STAGE_COMPUTE_BIT,
        });
    }
    const VkDescriptorSetLayoutCreateInfo setInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
        .bindingCount = uint32_t(bindings.size()),
        .pBindings = bindings.data(),
    };
    VK_CHECK(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout_));

    const VkPushConstantRange push{
        .stageFlags = VK_SHADER_STAGE_COMPUTE_BIT,
        .offset = 0,
        .size = pushConstantBytes,
    };
    const VkPipelineLayoutCreateInfo layoutInfo{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
        .setLayoutCount = 1,
        .pSetLayouts = &setLayout_,
        .pushConstantRangeCount = pushConstantBytes > 0 ? 1u : 0u,
        .pPushConstantRanges = &push,
    };
    VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout_));

    const VkShaderModuleCreateInfo moduleInfo{
        .sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
        .codeSize = spirv.size_bytes(),
        .pCode = spirv.data(),
    };
    VkShaderModule module = VK_NULL_HANDLE;
    VK_CHECK(vkCreateShaderModule(device, &moduleInfo, nullptr, &module));
    // Specialization constants: the driver compiles the values in, so code they switch off
    // is removed, not branched around.
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t i = 0; i < specialization.size(); ++i) {
        entries.push_back({.constantID = i, .offset = 4 * i, .size = 4});
    }
    const VkSpecializationInfo specInfo{
        .mapEntryCount = uint32_t(entries.size()),
        .pMapEntries = entries.data(),
        .dataSize = specialization.size_bytes(),
        .pData = specialization.data(),
    };
    const VkComputePipelineCreateInfo pipelineInfo{
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .flags = ctx.ReportsPipelineStatistics()
                     ? VkPipelineCreateFlags(VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR)
                     : 0u,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
                  .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = module,
                  .pName = "main",
                  .pSpecializationInfo = specialization.empty() ? nullptr : &specInfo},
        .layout = layout_,
    };
    VK_CHECK(
        vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline_));
    vkDestroyShaderModule(device, module, nullptr);

    const VkDescriptorPoolSize poolSizes[] = {
        {.type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
         .descriptorCount = storageBuffers + trailingStorageBuffers},
        {.type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, .descriptorCount = uniformBuffers},
    };
    const VkDescriptorPoolCreateInfo poolInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
        .maxSets = 1,
        .poolSizeCount = uniformBuffers > 0 ? 2u : 1u,
        .pPoolSizes = poolSizes,
    };
    VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool_));
    const VkDescriptorSetAllocateInfo allocInfo{
        .sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
        .descriptorPool = pool_,
        .descriptorSetCount = 1,
        .pSetLayouts = &setLayout_,
    };
    VK_CHECK(vkAllocateDescriptorSets(device, &allocInfo, &set_));
}

ComputePipeline::~ComputePipeline() {
    VkDevice device = ctx_.Device();
    vkDestroyDescriptorPool(device, pool_, nullptr);
    vkDestroyPipeline(device, pipeline_, nullptr);
    vkDestroyPipelineLayout(device, layout_, nullptr);
    vkDestroyDescriptorSetLayout(device, setLayout_, nullptr);
}

VkDescriptorType ComputePipeline::DescriptorType(uint32_t binding) const {
    const bool uniform = binding >= storageBuffers_ && binding < storageBuffers_ + uniformBuffers_;
    return uniform ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

void ComputePipeline::BindBuffers(std::span<const VkBuffer> buffers) {
    std::vector<VkDescriptorBufferInfo> infos;
    std::vector<VkWriteDescriptorSet> writes;
    infos.reserve(buffers.size());
    for (uint32_t i = 0; i < buffers.size(); ++i) {
        infos.push_back({.buffer = buffers[i], .offset = 0, .range = VK_WHOLE_SIZE});
        writes.push_back({
            .sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET,
            .dstSet = set_,
            .dstBinding = i,
            .descriptorCount = 1,
            .descriptorType = DescriptorType(i),
            .pBufferInfo = &infos.back(),
        });
    }
    vkUpdateDescriptorSets(ctx_.Device(), uint32_t(writes.size()), writes.data(), 0, nullptr);
}

void ComputePipeline::Dispatch(VkCommandBuffer cmd, const void* pushConstants, uint32_t groupsX,
                               uint32_t groupsY) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
    if (pushConstantBytes_ > 0) {
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes_,
                           pushConstants);
    }
    vkCmdDispatch(cmd, groupsX, groupsY, 1);
}

std::vector<PipelineStatistic> ComputePipeline::Statistics() const {
    std::vector<PipelineStatistic> result;
    if (!ctx_.ReportsPipelineStatistics())
        return result;
    const VkPipelineInfoKHR pipelineInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_INFO_KHR,
                                         .pipeline = pipeline_};
    uint32_t executables = 0;
    VK_CHECK(
        vkGetPipelineExecutablePropertiesKHR(ctx_.Device(), &pipelineInfo, &executables, nullptr));
    std::vector<VkPipelineExecutablePropertiesKHR> props(
        executables, {.sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_PROPERTIES_KHR});
    VK_CHECK(vkGetPipelineExecutablePropertiesKHR(ctx_.Device(), &pipelineInfo, &executables,
                                                  props.data()));
    for (uint32_t e = 0; e < executables; ++e) {
        const VkPipelineExecutableInfoKHR info{
            .sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INFO_KHR,
            .pipeline = pipeline_,
            .executableIndex = e};
        uint32_t count = 0;
        VK_CHECK(vkGetPipelineExecutableStatisticsKHR(ctx_.Device(), &info, &count, nullptr));
        std::vector<VkPipelineExecutableStatisticKHR> stats(
            count, {.sType = VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_STATISTIC_KHR});
        VK_CHECK(vkGetPipelineExecutableStatisticsKHR(ctx_.Device(), &info, &count, stats.data()));
        for (const VkPipelineExecutableStatisticKHR& s : stats) {
            double value = 0.0;
            switch (s.format) {
                case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_BOOL32_KHR:
                    value = s.value.b32 ? 1.0 : 0.0;
                    break;
                case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_INT64_KHR:
                    value = double(s.value.i64);
                    break;
                case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_UINT64_KHR:
                    value = double(s.value.u64);
                    break;
                case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_FLOAT64_KHR:
                    value = s.value.f64;
                    break;
                default:
                    continue;
            }
            result.push_back({.executable = props[e].name, .name = s.name, .value = value});
        }
    }
    return result;
}

}  // namespace aperture::vk
