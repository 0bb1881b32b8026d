#include "tracer/kernels/geometry_placement.h"

#include <algorithm>
#include <stdexcept>

namespace aperture {

GeometryPlacement AutoPlacement(VkPhysicalDeviceType type, size_t shapes, size_t materials,
                                const VkPhysicalDeviceLimits& limits) {
    const bool uniformFits =
        PlacementMisfit(GeometryPlacement::Uniform, shapes, materials, limits).empty();
    return type == VK_PHYSICAL_DEVICE_TYPE_CPU && uniformFits ? GeometryPlacement::Uniform
                                                              : GeometryPlacement::Storage;
}

size_t SharedPlacementBytes(size_t shapes, size_t materials) {
    return std::max<size_t>(shapes, 1) * sizeof(gpu::GpuShape) +
           std::max<size_t>(materials, 1) * sizeof(gpu::GpuMaterial);
}

std::string PlacementMisfit(GeometryPlacement placement, size_t shapes, size_t materials,
                            const VkPhysicalDeviceLimits& limits) {
    const std::string counts =
        std::to_string(shapes) + " shapes and " + std::to_string(materials) + " materials";
    switch (placement) {
        case GeometryPlacement::Storage:
            return {};
        case GeometryPlacement::Uniform: {
            // The blocks' arrays have fixed lengths; the device must bind each one whole.
            const size_t block = std::max(gpu::kMaxUniformShapes * sizeof(gpu::GpuShape),
                                          gpu::kMaxUniformMaterials * sizeof(gpu::GpuMaterial));
            if (block > limits.maxUniformBufferRange) {
                return "the device's maxUniformBufferRange (" +
                       std::to_string(limits.maxUniformBufferRange) +
                       " B) is below the kernel's uniform block (" + std::to_string(block) + " B)";
            }
            if (shapes > gpu::kMaxUniformShapes || materials > gpu::kMaxUniformMaterials) {
                return counts + " exceed the uniform arrays (" +
                       std::to_string(gpu::kMaxUniformShapes) + " shapes, " +
                       std::to_string(gpu::kMaxUniformMaterials) + " materials)";
            }
            return {};
        }
        case GeometryPlacement::Shared: {
            if (shapes == 0)
                return "the scene has no shapes";
            const size_t need = SharedPlacementBytes(shapes, materials) + kKernelSharedBytes;
            if (need > limits.maxComputeSharedMemorySize) {
                return counts + " need " + std::to_string(need) +
                       " B of shared memory, the device has " +
                       std::to_string(limits.maxComputeSharedMemorySize) + " B";
            }
            return {};
        }
    }
    return "unknown placement";
}

}  // namespace aperture
