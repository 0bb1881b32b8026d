#include "tracer/viewer/presenter.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "tracer/viewer/accumulator.h"
#include "tracer/vk/vk_check.h"

namespace aperture::viewer {

namespace {

VkInstance CreatePresentInstance(const GlfwApi& glfw) {
    if (volkInitialize() != VK_SUCCESS) {
        throw std::runtime_error("no Vulkan loader found (libvulkan.so.1)");
    }
    uint32_t count = 0;
    const char** required = glfw.glfwGetRequiredInstanceExtensions(&count);
    if (!required) {
        throw std::runtime_error(
            "the Vulkan loader offers no surface extension for this window system");
    }
    const VkApplicationInfo app{
        .sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
        .pApplicationName = "aperture view",
        .apiVersion = VK_API_VERSION_1_1,
    };
    const VkInstanceCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
        .pApplicationInfo = &app,
        .enabledExtensionCount = count,
        .ppEnabledExtensionNames = required,
    };
    VkInstance instance = VK_NULL_HANDLE;
    VK_CHECK(vkCreateInstance(&info, nullptr, &instance));
    return instance;
}

}  // namespace

Presenter::Presenter(const GlfwApi& glfw, GLFWwindow* window, const std::string& preferredDevice)
    : glfw_(glfw), window_(window) {
    instance_ = CreatePresentInstance(glfw);
#define APERTURE_LOAD_INSTANCE(name) \
    vi_.name = reinterpret_cast<PFN_##name>(vkGetInstanceProcAddr(instance_, #name));
    APERTURE_PRESENT_INSTANCE_FUNCTIONS(APERTURE_LOAD_INSTANCE)
#undef APERTURE_LOAD_INSTANCE
    // GLFW was built against its own loader handle; the surface entry points it looks up
    // with that handle accept this instance, which the same libvulkan.so.1 created.
    VK_CHECK(glfw.glfwCreateWindowSurface(instance_, window_, nullptr, &surface_));
    PickDevice(preferredDevice);

    const float priority = 1.0f;
    const VkDeviceQueueCreateInfo queue{
        .sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
        .queueFamilyIndex = queueFamily_,
        .queueCount = 1,
        .pQueuePriorities = &priority,
    };
    const char* extensions[] = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    const VkDeviceCreateInfo deviceInfo{
        .sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
        .queueCreateInfoCount = 1,
        .pQueueCreateInfos = &queue,
        .enabledExtensionCount = 1,
        .ppEnabledExtensionNames = extensions,
    };
    VK_CHECK(vi_.vkCreateDevice(physical_, &deviceInfo, nullptr, &device_));
#define APERTURE_LOAD_DEVICE(name) \
    vd_.name = reinterpret_cast<PFN_##name>(vi_.vkGetDeviceProcAddr(device_, #name));
    APERTURE_PRESENT_DEVICE_FUNCTIONS(APERTURE_LOAD_DEVICE)
#undef APERTURE_LOAD_DEVICE
    vd_.vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

    const VkCommandPoolCreateInfo poolInfo{
        .sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
        .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT,
        .queueFamilyIndex = queueFamily_,
    };
    VK_CHECK(vd_.vkCreateCommandPool(device_, &poolInfo, nullptr, &pool_));
    const VkCommandBufferAllocateInfo alloc{
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
        .commandPool = pool_,
        .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
        .commandBufferCount = 1,
    };
    VK_CHECK(vd_.vkAllocateCommandBuffers(device_, &alloc, &cmd_));
    // Signalled, so the first Present need not special-case its wait.
    const VkFenceCreateInfo fenceInfo{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO,
                                      .flags = VK_FENCE_CREATE_SIGNALED_BIT};
    VK_CHECK(vd_.vkCreateFence(device_, &fenceInfo, nullptr, &fence_));
    const VkSemaphoreCreateInfo semInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VK_CHECK(vd_.vkCreateSemaphore(device_, &semInfo, nullptr, &acquired_));
    CreateSwapchain();
}

Presenter::~Presenter() {
    if (device_ != VK_NULL_HANDLE) {
        vd_.vkDeviceWaitIdle(device_);
        DestroySwapchain();
        if (staging_ != VK_NULL_HANDLE) {
            vd_.vkDestroyBuffer(device_, staging_, nullptr);
            vd_.vkFreeMemory(device_, stagingMemory_, nullptr);
        }
        vd_.vkDestroySemaphore(device_, acquired_, nullptr);
        vd_.vkDestroyFence(device_, fence_, nullptr);
        vd_.vkDestroyCommandPool(device_, pool_, nullptr);
        vd_.vkDestroyDevice(device_, nullptr);
    }
    if (surface_ != VK_NULL_HANDLE)
        vi_.vkDestroySurfaceKHR(instance_, surface_, nullptr);
    if (instance_ != VK_NULL_HANDLE)
        vi_.vkDestroyInstance(instance_, nullptr);
}

void Presenter::PickDevice(const std::string& preferredDevice) {
    uint32_t count = 0;
    VK_CHECK(vi_.vkEnumeratePhysicalDevices(instance_, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vi_.vkEnumeratePhysicalDevices(instance_, &count, devices.data()));
    bool found = false;
    for (VkPhysicalDevice d : devices) {
        uint32_t extCount = 0;
        VK_CHECK(vi_.vkEnumerateDeviceExtensionProperties(d, nullptr, &extCount, nullptr));
        std::vector<VkExtensionProperties> exts(extCount);
        VK_CHECK(vi_.vkEnumerateDeviceExtensionProperties(d, nullptr, &extCount, exts.data()));
        const bool swapchain = std::any_of(exts.begin(), exts.end(), [](const auto& e) {
            return std::strcmp(e.extensionName, VK_KHR_SWAPCHAIN_EXTENSION_NAME) == 0;
        });
        if (!swapchain)
            continue;
        uint32_t familyCount = 0;
        vi_.vkGetPhysicalDeviceQueueFamilyProperties(d, &familyCount, nullptr);
        for (uint32_t f = 0; f < familyCount; ++f) {
            VkBool32 supported = VK_FALSE;
            VK_CHECK(vi_.vkGetPhysicalDeviceSurfaceSupportKHR(d, f, surface_, &supported));
            if (!supported)
                continue;
            VkPhysicalDeviceProperties props;
            vi_.vkGetPhysicalDeviceProperties(d, &props);
            // The first presenting device, replaced by the renderer's own if it can present.
            if (!found || props.deviceName == preferredDevice) {
                physical_ = d;
                queueFamily_ = f;
                deviceName_ = props.deviceName;
                found = true;
            }
            break;
        }
    }
    if (!found)
        throw std::runtime_error("no Vulkan device can present to this window");
}

void Presenter::CreateSwapchain() {
    int fbWidth = 0, fbHeight = 0;
    glfw_.glfwGetFramebufferSize(window_, &fbWidth, &fbHeight);
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vi_.vkGetPhysicalDeviceSurfaceCapabilitiesKHR(physical_, surface_, &caps));
    if (caps.currentExtent.width != UINT32_MAX) {
        extent_ = caps.currentExtent;
    } else {
        extent_.width = std::clamp(uint32_t(std::max(fbWidth, 0)), caps.minImageExtent.width,
                                   caps.maxImageExtent.width);
        extent_.height = std::clamp(uint32_t(std::max(fbHeight, 0)), caps.minImageExtent.height,
                                    caps.maxImageExtent.height);
    }
    if (extent_.width == 0 || extent_.height == 0)
        return;  // minimised: try again later
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT)) {
        throw std::runtime_error("the swapchain of '" + deviceName_ + "' cannot be a copy target");
    }

    uint32_t count = 0;
    VK_CHECK(vi_.vkGetPhysicalDeviceSurfaceFormatsKHR(physical_, surface_, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    VK_CHECK(vi_.vkGetPhysicalDeviceSurfaceFormatsKHR(physical_, surface_, &count, formats.data()));
    // A copy moves bytes unchanged, so any 8-bit BGRA/RGBA format shows the sRGB-encoded
    // bytes as they are (an _SRGB format reads them as sRGB, a UNORM one passes them on).
    const VkFormat preferred[] = {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_B8G8R8A8_SRGB,
                                  VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_SRGB};
    const VkSurfaceFormatKHR* chosen = nullptr;
    for (VkFormat want : preferred) {
        for (const VkSurfaceFormatKHR& f : formats) {
            if (f.format == want && !chosen)
                chosen = &f;
        }
    }
    if (!chosen)
        throw std::runtime_error("the window offers no 8-bit RGBA or BGRA swapchain format");
    format_ = chosen->format;
    bgra_ = format_ == VK_FORMAT_B8G8R8A8_UNORM || format_ == VK_FORMAT_B8G8R8A8_SRGB;

    VK_CHECK(vi_.vkGetPhysicalDeviceSurfacePresentModesKHR(physical_, surface_, &count, nullptr));
    std::vector<VkPresentModeKHR> modes(count);
    VK_CHECK(
        vi_.vkGetPhysicalDeviceSurfacePresentModesKHR(physical_, surface_, &count, modes.data()));
    // Mailbox or immediate never block the render loop on a vertical blank; FIFO always exists.
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
    for (VkPresentModeKHR m : {VK_PRESENT_MODE_IMMEDIATE_KHR, VK_PRESENT_MODE_MAILBOX_KHR}) {
        if (std::find(modes.begin(), modes.end(), m) != modes.end())
            mode = m;
    }
    uint32_t imageCount = caps.minImageCount + 1;
    if (caps.maxImageCount > 0)
        imageCount = std::min(imageCount, caps.maxImageCount);

    VkSwapchainKHR old = swapchain_;
    const VkSwapchainCreateInfoKHR info{
        .sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
        .surface = surface_,
        .minImageCount = imageCount,
        .imageFormat = format_,
        .imageColorSpace = chosen->colorSpace,
        .imageExtent = extent_,
        .imageArrayLayers = 1,
        .imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT,
        .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
        .preTransform = caps.currentTransform,
        .compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha &
                                                            -caps.supportedCompositeAlpha),
        .presentMode = mode,
        .clipped = VK_TRUE,
        .oldSwapchain = old,
    };
    VK_CHECK(vd_.vkCreateSwapchainKHR(device_, &info, nullptr, &swapchain_));
    if (old != VK_NULL_HANDLE)
        vd_.vkDestroySwapchainKHR(device_, old, nullptr);
    VK_CHECK(vd_.vkGetSwapchainImagesKHR(device_, swapchain_, &count, nullptr));
    images_.resize(count);
    VK_CHECK(vd_.vkGetSwapchainImagesKHR(device_, swapchain_, &count, images_.data()));
    const VkSemaphoreCreateInfo semInfo{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (VkSemaphore s : rendered_)
        vd_.vkDestroySemaphore(device_, s, nullptr);
    rendered_.assign(count, VK_NULL_HANDLE);
    for (VkSemaphore& s : rendered_)
        VK_CHECK(vd_.vkCreateSemaphore(device_, &semInfo, nullptr, &s));
}

void Presenter::DestroySwapchain() {
    for (VkSemaphore s : rendered_)
        vd_.vkDestroySemaphore(device_, s, nullptr);
    rendered_.clear();
    images_.clear();
    if (swapchain_ != VK_NULL_HANDLE)
        vd_.vkDestroySwapchainKHR(device_, swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
}

void Presenter::EnsureStaging(VkDeviceSize bytes) {
    if (bytes <= stagingBytes_)
        return;
    if (staging_ != VK_NULL_HANDLE) {
        vd_.vkDestroyBuffer(device_, staging_, nullptr);
        vd_.vkFreeMemory(device_, stagingMemory_, nullptr);
    }
    const VkBufferCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
        .size = bytes,
        .usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
        .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
    };
    VK_CHECK(vd_.vkCreateBuffer(device_, &info, nullptr, &staging_));
    VkMemoryRequirements req;
    vd_.vkGetBufferMemoryRequirements(device_, staging_, &req);
    VkPhysicalDeviceMemoryProperties mem;
    vi_.vkGetPhysicalDeviceMemoryProperties(physical_, &mem);
    const VkMemoryPropertyFlags want =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    uint32_t type = UINT32_MAX;
    for (uint32_t i = 0; i < mem.memoryTypeCount && type == UINT32_MAX; ++i) {
        if ((req.memoryTypeBits & (1u << i)) && (mem.memoryTypes[i].propertyFlags & want) == want)
            type = i;
    }
    if (type == UINT32_MAX)
        throw std::runtime_error("no host-visible coherent memory for the staging buffer");
    const VkMemoryAllocateInfo alloc{
        .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
        .allocationSize = req.size,
        .memoryTypeIndex = type,
    };
    VK_CHECK(vd_.vkAllocateMemory(device_, &alloc, nullptr, &stagingMemory_));
    VK_CHECK(vd_.vkBindBufferMemory(device_, staging_, stagingMemory_, 0));
    VK_CHECK(vd_.vkMapMemory(device_, stagingMemory_, 0, VK_WHOLE_SIZE, 0, &stagingMapped_));
    stagingBytes_ = bytes;
}

bool Presenter::Present(const std::vector<uint8_t>& image, int width, int height) {
    int fbWidth = 0, fbHeight = 0;
    glfw_.glfwGetFramebufferSize(window_, &fbWidth, &fbHeight);
    if (fbWidth == 0 || fbHeight == 0)
        return false;
    // The previous copy must be done before the staging buffer or a semaphore is reused.
    VK_CHECK(vd_.vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));
    if (swapchain_ == VK_NULL_HANDLE || uint32_t(fbWidth) != extent_.width ||
        uint32_t(fbHeight) != extent_.height) {
        vd_.vkDeviceWaitIdle(device_);
        CreateSwapchain();
        if (swapchain_ == VK_NULL_HANDLE || extent_.width == 0)
            return false;
    }
    uint32_t index = 0;
    VkResult acquire = vd_.vkAcquireNextImageKHR(device_, swapchain_, UINT64_MAX, acquired_,
                                                 VK_NULL_HANDLE, &index);
    if (acquire == VK_ERROR_OUT_OF_DATE_KHR) {
        vd_.vkDeviceWaitIdle(device_);
        CreateSwapchain();
        return false;
    }
    if (acquire != VK_SUBOPTIMAL_KHR)
        VK_CHECK(acquire);

    lastFrame_ = FitToExtent(image, width, height, int(extent_.width), int(extent_.height));
    lastExtent_ = extent_;
    EnsureStaging(lastFrame_.size());
    std::memcpy(stagingMapped_, lastFrame_.data(), lastFrame_.size());

    VK_CHECK(vd_.vkResetFences(device_, 1, &fence_));
    VK_CHECK(vd_.vkResetCommandBuffer(cmd_, 0));
    const VkCommandBufferBeginInfo begin{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                         .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    VK_CHECK(vd_.vkBeginCommandBuffer(cmd_, &begin));
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageMemoryBarrier toCopy{
        .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER,
        .srcAccessMask = 0,
        .dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT,
        .oldLayout = VK_IMAGE_LAYOUT_UNDEFINED,  // every pixel is overwritten
        .newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .image = images_[index],
        .subresourceRange = range,
    };
    vd_.vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             0, 0, nullptr, 0, nullptr, 1, &toCopy);
    const VkBufferImageCopy region{
        .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
        .imageExtent = {extent_.width, extent_.height, 1},
    };
    vd_.vkCmdCopyBufferToImage(cmd_, staging_, images_[index], VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               1, &region);
    VkImageMemoryBarrier toPresent = toCopy;
    toPresent.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toPresent.dstAccessMask = 0;
    toPresent.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    toPresent.newLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    vd_.vkCmdPipelineBarrier(cmd_, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0, 0, nullptr, 0, nullptr, 1,
                             &toPresent);
    VK_CHECK(vd_.vkEndCommandBuffer(cmd_));

    const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
    const VkSubmitInfo submit{
        .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
        .waitSemaphoreCount = 1,
        .pWaitSemaphores = &acquired_,
        .pWaitDstStageMask = &waitStage,
        .commandBufferCount = 1,
        .pCommandBuffers = &cmd_,
        .signalSemaphoreCount = 1,
        .pSignalSemaphores = &rendered_[index],
    };
    VK_CHECK(vd_.vkQueueSubmit(queue_, 1, &submit, fence_));
    const VkPresentInfoKHR present{
        .sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
        .waitSemaphoreCount = 1,
        .pWaitSemaphores = &rendered_[index],
        .swapchainCount = 1,
        .pSwapchains = &swapchain_,
        .pImageIndices = &index,
    };
    const VkResult presented = vd_.vkQueuePresentKHR(queue_, &present);
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR ||
        acquire == VK_SUBOPTIMAL_KHR) {
        vd_.vkDeviceWaitIdle(device_);
        CreateSwapchain();
    } else {
        VK_CHECK(presented);
    }
    return true;
}

const std::vector<uint8_t>& Presenter::LastFrame(int* width, int* height) const {
    *width = int(lastExtent_.width);
    *height = int(lastExtent_.height);
    return lastFrame_;
}

}  // namespace aperture::viewer
