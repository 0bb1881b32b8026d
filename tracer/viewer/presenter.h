// Puts 8-bit images on a GLFW window through a Vulkan swapchain. The renderer's Context is
// headless (no surface extensions, compute queue only), so the presenter has its own
// instance and device; the image comes back to the host for accumulation anyway, and the
// simplest robust path from there is a staging buffer and vkCmdCopyBufferToImage onto the
// swapchain image. Its Vulkan functions live in its own tables: volk's globals belong to
// the renderer's instance and device (with --validate, to the layer), never to these.
#pragma once

#include <volk.h>

#include <cstdint>
#include <string>
#include <vector>

#include "tracer/viewer/glfw_library.h"

namespace aperture::viewer {

// One X per entry: clang-format cannot keep these lists stable.
// clang-format off
#define APERTURE_PRESENT_INSTANCE_FUNCTIONS(X)   \
    X(vkDestroyInstance)                         \
    X(vkEnumeratePhysicalDevices)                \
    X(vkGetPhysicalDeviceProperties)             \
    X(vkGetPhysicalDeviceQueueFamilyProperties)  \
    X(vkGetPhysicalDeviceMemoryProperties)       \
    X(vkEnumerateDeviceExtensionProperties)      \
    X(vkCreateDevice)                            \
    X(vkGetDeviceProcAddr)                       \
    X(vkDestroySurfaceKHR)                       \
    X(vkGetPhysicalDeviceSurfaceSupportKHR)      \
    X(vkGetPhysicalDeviceSurfaceCapabilitiesKHR) \
    X(vkGetPhysicalDeviceSurfaceFormatsKHR)      \
    X(vkGetPhysicalDeviceSurfacePresentModesKHR)
// clang-format on

// One X per entry: clang-format cannot keep these lists stable.
// clang-format off
#define APERTURE_PRESENT_DEVICE_FUNCTIONS(X) \
    X(vkDestroyDevice)                       \
    X(vkGetDeviceQueue)                      \
    X(vkDeviceWaitIdle)                      \
    X(vkCreateSwapchainKHR)                  \
    X(vkDestroySwapchainKHR)                 \
    X(vkGetSwapchainImagesKHR)               \
    X(vkAcquireNextImageKHR)                 \
    X(vkQueuePresentKHR)                     \
    X(vkQueueSubmit)                         \
    X(vkCreateCommandPool)                   \
    X(vkDestroyCommandPool)                  \
    X(vkAllocateCommandBuffers)              \
    X(vkBeginCommandBuffer)                  \
    X(vkEndCommandBuffer)                    \
    X(vkResetCommandBuffer)                  \
    X(vkCmdPipelineBarrier)                  \
    X(vkCmdCopyBufferToImage)                \
    X(vkCreateSemaphore)                     \
    X(vkDestroySemaphore)                    \
    X(vkCreateFence)                         \
    X(vkDestroyFence)                        \
    X(vkWaitForFences)                       \
    X(vkResetFences)                         \
    X(vkCreateBuffer)                        \
    X(vkDestroyBuffer)                       \
    X(vkGetBufferMemoryRequirements)         \
    X(vkAllocateMemory)                      \
    X(vkFreeMemory)                          \
    X(vkBindBufferMemory)                    \
    X(vkMapMemory)                           \
    X(vkUnmapMemory)
// clang-format on

class Presenter {
public:
    /// Creates an instance with GLFW's surface extensions, the window's surface and a device
    /// with a present-capable queue, preferring a device whose name equals `preferredDevice`
    /// (the renderer's). Throws std::runtime_error when no device can present to it.
    Presenter(const GlfwApi& glfw, GLFWwindow* window, const std::string& preferredDevice);
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    /// Whether images must be BGRA (the swapchain's byte order) rather than RGBA.
    bool Bgra() const { return bgra_; }
    const std::string& DeviceName() const { return deviceName_; }

    /// Shows a width x height 4-byte image, fitted to the window. Rebuilds the swapchain when
    /// the window's size changed or the swapchain is out of date; returns false when nothing
    /// was shown (a minimised window, or a rebuild that drops this frame).
    bool Present(const std::vector<uint8_t>& image, int width, int height);

    /// The 4-byte image last copied to the swapchain and its size (what the window shows).
    const std::vector<uint8_t>& LastFrame(int* width, int* height) const;

private:
    struct InstanceFns {
#define APERTURE_PFN(name) PFN_##name name = nullptr;
        APERTURE_PRESENT_INSTANCE_FUNCTIONS(APERTURE_PFN)
    };
    struct DeviceFns {
        APERTURE_PRESENT_DEVICE_FUNCTIONS(APERTURE_PFN)
#undef APERTURE_PFN
    };

    void PickDevice(const std::string& preferredDevice);
    void CreateSwapchain();
    void DestroySwapchain();
    void EnsureStaging(VkDeviceSize bytes);

    const GlfwApi& glfw_;
    GLFWwindow* window_;
    InstanceFns vi_;
    DeviceFns vd_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    std::string deviceName_;
    uint32_t queueFamily_ = 0;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VkSemaphore acquired_ = VK_NULL_HANDLE;

    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    bool bgra_ = true;
    VkExtent2D extent_{0, 0};
    std::vector<VkImage> images_;
    std::vector<VkSemaphore> rendered_;  // one per swapchain image: reusable once it is presented

    VkBuffer staging_ = VK_NULL_HANDLE;
    VkDeviceMemory stagingMemory_ = VK_NULL_HANDLE;
    VkDeviceSize stagingBytes_ = 0;
    void* stagingMapped_ = nullptr;

    std::vector<uint8_t> lastFrame_;
    VkExtent2D lastExtent_{0, 0};
};

}  // namespace aperture::viewer
