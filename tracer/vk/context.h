// The Vulkan instance, the chosen physical device and one compute queue: everything the
// renderer needs from Vulkan, with no windowing. Picks a discrete GPU when present, else
// the first integrated, virtual or CPU device (lavapipe).
#pragma once

#include <volk.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace aperture::vk {

struct DeviceInfo {
    uint32_t index = 0;  // position in vkEnumeratePhysicalDevices order
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    uint32_t apiVersion = 0;
    std::string driver;  // driver name and info, e.g. "llvmpipe Mesa 22.3.6 (LLVM 15.0.6)"
    VkPhysicalDevice handle = VK_NULL_HANDLE;

    std::string TypeName() const;
    std::string Describe() const;  // "0: NAME (discrete GPU, Vulkan 1.3, DRIVER)"
};

struct ContextOptions {
    std::string device;       // index or a case-insensitive substring of the name; "" = best
    bool validation = false;  // enable VK_LAYER_KHRONOS_validation and count its errors
};

class Context {
public:
    /// Throws std::runtime_error with a readable message when no loader or device is found
    /// or the selector matches nothing (the message lists the devices).
    static std::unique_ptr<Context> Create(const ContextOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkDevice Device() const { return device_; }
    VkPhysicalDevice PhysicalDevice() const { return info_.handle; }
    const DeviceInfo& Info() const { return info_; }
    const VkPhysicalDeviceLimits& Limits() const { return limits_; }
    /// VkPhysicalDeviceMaintenance3Properties::maxMemoryAllocationSize.
    VkDeviceSize MaxMemoryAllocationSize() const { return maxMemoryAllocationSize_; }
    VkQueue Queue() const { return queue_; }
    /// Valid bits of the compute queue's timestamps (0: no timestamps).
    uint32_t TimestampValidBits() const { return timestampValidBits_; }
    /// Whether the driver reports its compiled pipelines' statistics (registers, spills:
    /// VK_KHR_pipeline_executable_properties, enabled when the device has it).
    bool ReportsPipelineStatistics() const { return pipelineStatistics_; }

    /// A memory type index with all `required` property bits among `typeBits`, or -1.
    int FindMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const;

    /// Records commands into a one-time command buffer, submits it and waits for it.
    void Submit(const std::function<void(VkCommandBuffer)>& record);

    /// Validation-layer errors reported so far (0 unless options.validation).
    uint32_t ValidationErrors() const { return validationErrors_; }

private:
    Context() = default;

    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    DeviceInfo info_;
    VkPhysicalDeviceLimits limits_{};
    VkDeviceSize maxMemoryAllocationSize_ = 0;
    VkPhysicalDeviceMemoryProperties memory_{};
    VkDevice device_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    uint32_t timestampValidBits_ = 0;
    bool pipelineStatistics_ = false;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    uint32_t validationErrors_ = 0;

    friend VkBool32 VKAPI_CALL OnValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT*,
                                                   void*);
};

/// One process-wide context on the default device (APERTURE_DEVICE selects another), made on
/// first use: for tests and benchmarks, which share it instead of opening a device each.
Context& DefaultContext();

/// Every Vulkan device the loader sees, in enumeration order.
std::vector<DeviceInfo> ListDevices();

/// The loader's instance version as "1.3.239"; throws std::runtime_error without a loader.
std::string LoaderVersion();

}  // namespace aperture::vk
