#include "tracer/vk/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "tracer/vk/device_fault.h"
#include "tracer/vk/vk_check.h"

namespace aperture::vk {

namespace {

void InitLoader() {
    static const VkResult result = volkInitialize();
    if (result != VK_SUCCESS) {
        throw std::runtime_error(
            "no Vulkan loader found (libvulkan.so.1): install libvulkan1 and a driver, e.g. "
            "mesa-vulkan-drivers for lavapipe");
    }
}

bool HasLayer(const char* name) {
    uint32_t count = 0;
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
        return std::string(l.layerName) == name;
    });
}

VkInstance CreateInstance(bool validation) {
    InitLoader();
    const VkApplicationInfo app{
        .sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
        .pApplicationName = "aperture",
        .applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0),
        .pEngineName = "aperture",
        .apiVersion = VK_API_VERSION_1_2,
    };
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (validation) {
        const char* kValidation = "VK_LAYER_KHRONOS_validation";
        if (!HasLayer(kValidation)) {
            throw std::runtime_error(
                "--validate needs VK_LAYER_KHRONOS_validation (Debian: vulkan-validationlayers)");
        }
        layers.push_back(kValidation);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    const VkInstanceCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
        .pApplicationInfo = &app,
        .enabledLayerCount = uint32_t(layers.size()),
        .ppEnabledLayerNames = layers.data(),
        .enabledExtensionCount = uint32_t(extensions.size()),
        .ppEnabledExtensionNames = extensions.data(),
    };
    VkInstance instance = VK_NULL_HANDLE;
    const VkResult result = vkCreateInstance(&info, nullptr, &instance);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER) {
        throw std::runtime_error("no Vulkan 1.2 driver found (vkCreateInstance: " +
                                 std::string(ResultName(result)) + ")");
    }
    VK_CHECK(result);
    volkLoadInstanceOnly(instance);
    return instance;
}

std::vector<DeviceInfo> EnumerateDevices(VkInstance instance) {
    uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> handles(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, handles.data()));
    std::vector<DeviceInfo> devices;
    for (uint32_t i = 0; i < count; ++i) {
        VkPhysicalDeviceDriverProperties driver{
            .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
        VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                          .pNext = &driver};
        vkGetPhysicalDeviceProperties2(handles[i], &props);
        devices.push_back(DeviceInfo{
            .index = i,
            .name = props.properties.deviceName,
            .type = props.properties.deviceType,
            .apiVersion = props.properties.apiVersion,
            .driver = std::string(driver.driverName) + " " + driver.driverInfo,
            .handle = handles[i],
        });
    }
    return devices;
}

int TypeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return 3;
        default:
            return 4;
    }
}

std::string Lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

const DeviceInfo& PickDevice(const std::vector<DeviceInfo>& devices, const std::string& selector) {
    if (devices.empty()) {
        throw std::runtime_error(
            "no Vulkan device found (for the CPU: apt-get install mesa-vulkan-drivers)");
    }
    if (selector.empty()) {
        return *std::min_element(devices.begin(), devices.end(), [](const auto& a, const auto& b) {
            return TypeRank(a.type) < TypeRank(b.type);
        });
    }
    const bool numeric = std::all_of(selector.begin(), selector.end(), ::isdigit);
    for (const DeviceInfo& d : devices) {
        if (numeric ? std::to_string(d.index) == selector
                    : Lower(d.name).find(Lower(selector)) != std::string::npos) {
            return d;
        }
    }
    std::string list;
    for (const DeviceInfo& d : devices)
        list += "\n  " + d.Describe();
    throw std::runtime_error("no Vulkan device matches '" + selector + "'; devices:" + list);
}

bool HasDeviceExtension(VkPhysicalDevice device, const char* name) {
    uint32_t count = 0;
    VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
    std::vector<VkExtensionProperties> extensions(count);
    VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()));
    for (const VkExtensionProperties& e : extensions) {
        if (std::string(e.extensionName) == name)
            return true;
    }
    return false;
}

uint32_t FindComputeQueueFamily(VkPhysicalDevice device, uint32_t* timestampValidBits) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (uint32_t i = 0; i < count; ++i) {
        if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) {
            *timestampValidBits = families[i].timestampValidBits;
            return i;
        }
    }
    throw std::runtime_error("the Vulkan device has no compute queue");
}

}  // namespace

VkBool32 VKAPI_CALL OnValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                        VkDebugUtilsMessageTypeFlagsEXT,
                                        const VkDebugUtilsMessengerCallbackDataEXT* data,
                                        void* user) {
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        static_cast<Context*>(user)->validationErrors_++;
        std::fprintf(stderr, "vulkan validation error: %s\n", data->pMessage);
    } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        std::fprintf(stderr, "vulkan validation warning: %s\n", data->pMessage);
    }
    return VK_FALSE;
}

std::string DeviceInfo::TypeName() const {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return "discrete GPU";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return "integrated GPU";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return "virtual GPU";
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return "CPU";
        default:
            return "other";
    }
}

std::string DeviceInfo::Describe() const {
    return std::to_string(index) + ": " + name + " (" + TypeName() + ", Vulkan " +
           std::to_string(VK_API_VERSION_MAJOR(apiVersion)) + "." +
           std::to_string(VK_API_VERSION_MINOR(apiVersion)) + ", " + driver + ")";
}

Context& DefaultContext() {
    static const std::unique_ptr<Context> ctx = [] {
        const char* device = std::getenv("APERTURE_DEVICE");
        return Context::Create(ContextOptions{.device = device ? device : ""});
    }();
    return *ctx;
}

std::string LoaderVersion() {
    InitLoader();
    uint32_t version = VK_API_VERSION_1_0;
    if (vkEnumerateInstanceVersion)
        VK_CHECK(vkEnumerateInstanceVersion(&version));
    return std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
           std::to_string(VK_API_VERSION_MINOR(version)) + "." +
           std::to_string(VK_API_VERSION_PATCH(version));
}

std::vector<DeviceInfo> ListDevices() {
    VkInstance instance = CreateInstance(false);
    std::vector<DeviceInfo> devices = EnumerateDevices(instance);
    vkDestroyInstance(instance, nullptr);
    for (DeviceInfo& d : devices)
        d.handle = VK_NULL_HANDLE;
    return devices;
}

std::unique_ptr<Context> Context::Create(const ContextOptions& options) {
    std::unique_ptr<Context> ctx(new Context());
    ctx->instance_ = CreateInstance(options.validation);
    if (options.validation) {
        const VkDebugUtilsMessengerCreateInfoEXT info{
            .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
            .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
            .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
            .pfnUserCallback = OnValidationMessage,
            .pUserData = ctx.get(),
        };
        VK_CHECK(vkCreateDebugUtilsMessengerEXT(ctx->instance_, &info, nullptr, &ctx->messenger_));
    }
    const std::vector<DeviceInfo> devices = EnumerateDevices(ctx->instance_);
    ctx->info_ = PickDevice(devices, options.device);
    if (ctx->info_.apiVersion < VK_API_VERSION_1_2) {
        throw std::runtime_error("device '" + ctx->info_.name + "' supports only Vulkan " +
                                 std::to_string(VK_API_VERSION_MAJOR(ctx->info_.apiVersion)) + "." +
                                 std::to_string(VK_API_VERSION_MINOR(ctx->info_.apiVersion)) +
                                 "; Aperture needs 1.2");
    }
    VkPhysicalDeviceMaintenance3Properties maintenance3{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                      .pNext = &maintenance3};
    vkGetPhysicalDeviceProperties2(ctx->info_.handle, &props);
    ctx->limits_ = props.properties.limits;
    ctx->maxMemoryAllocationSize_ = maintenance3.maxMemoryAllocationSize;
    vkGetPhysicalDeviceMemoryProperties(ctx->info_.handle, &ctx->memory_);

    ctx->queueFamily_ = FindComputeQueueFamily(ctx->info_.handle, &ctx->timestampValidBits_);
    const float priority = 1.0f;
    const VkDeviceQueueCreateInfo queue{
        .sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
        .queueFamilyIndex = ctx->queueFamily_,
        .queueCount = 1,
        .pQueuePriorities = &priority,
    };
    // Pipeline statistics cost nothing until asked for, and tell register pressure on a GPU.
    const char* statisticsExtension = VK_KHR_PIPELINE_EXECUTABLE_PROPERTIES_EXTENSION_NAME;
    VkPhysicalDevicePipelineExecutablePropertiesFeaturesKHR statisticsFeature{
        .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PIPELINE_EXECUTABLE_PROPERTIES_FEATURES_KHR};
    if (HasDeviceExtension(ctx->info_.handle, statisticsExtension)) {
        VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2,
                                           .pNext = &statisticsFeature};
        vkGetPhysicalDeviceFeatures2(ctx->info_.handle, &features);
        ctx->pipelineStatistics_ = statisticsFeature.pipelineExecutableInfo == VK_TRUE;
    }
    statisticsFeature.pNext = nullptr;
    const VkDeviceCreateInfo deviceInfo{
        .sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
        .pNext = ctx->pipelineStatistics_ ? &statisticsFeature : nullptr,
        .queueCreateInfoCount = 1,
        .pQueueCreateInfos = &queue,
        .enabledExtensionCount = ctx->pipelineStatistics_ ? 1u : 0u,
        .ppEnabledExtensionNames = &statisticsExtension,
    };
    VK_CHECK(vkCreateDevice(ctx->info_.handle, &deviceInfo, nullptr, &ctx->device_));
    volkLoadDevice(ctx->device_);
    vkGetDeviceQueue(ctx->device_, ctx->queueFamily_, 0, &ctx->queue_);

    const VkCommandPoolCreateInfo poolInfo{
        .sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
        .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
        .queueFamilyIndex = ctx->queueFamily_,
    };
    VK_CHECK(vkCreateCommandPool(ctx->device_, &poolInfo, nullptr, &ctx->commandPool_));
    const VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vkCreateFence(ctx->device_, &fenceInfo, nullptr, &ctx->fence_));
    return ctx;
}

Context::~Context() {
    if (device_ != VK_NULL_HANDLE) {
        vkDeviceWaitIdle(device_);
        vkDestroyFence(device_, fence_, nullptr);
        vkDestroyCommandPool(device_, commandPool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_ != VK_NULL_HANDLE)
        vkDestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
    if (instance_ != VK_NULL_HANDLE)
        vkDestroyInstance(instance_, nullptr);
}

int Context::FindMemoryType(uint32_t typeBits, VkMemoryPropertyFlags required) const {
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
        if ((typeBits & (1u << i)) &&
            (memory_.memoryTypes[i].propertyFlags & required) == required) {
            return int(i);
        }
    }
    return -1;
}

void Context::Submit(const std::function<void(VkCommandBuffer)>& record) {
    const VkCommandBufferAllocateInfo alloc{
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
        .commandPool = commandPool_,
        .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
        .commandBufferCount = 1,
    };
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
    const VkCommandBufferBeginInfo begin{
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
        .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT,
    };
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    record(cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));
    const VkSubmitInfo submit{
        .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
        .commandBufferCount = 1,
        .pCommandBuffers = &cmd,
    };
    VK_CHECK(vkResetFences(device_, 1, &fence_));
    VK_CHECK(vkQueueSubmit(queue_, 1, &submit, fence_));
    const VkResult waited = vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX);
    vkFreeCommandBuffers(device_, commandPool_, 1, &cmd);
    VK_CHECK(waited);
    if (const VkResult injected = InjectedFault(FaultSite::Submit); injected != VK_SUCCESS)
        FailVk("vkWaitForFences (injected by APERTURE_INJECT_FAULT)", injected, __FILE__, __LINE__);
}

}  // namespace aperture::vk
