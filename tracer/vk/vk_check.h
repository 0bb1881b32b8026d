// Always-on checking of Vulkan results: a failed call names itself, the source line and the
// VkResult. A lost device or exhausted memory throws vk::DeviceFault (device_fault.h), which
// the render command reports after writing what it accumulated; any other failure is a
// programming error and aborts.
#pragma once

#include <volk.h>

namespace aperture::vk {

const char* ResultName(VkResult result);
[[noreturn]] void FailVk(const char* call, VkResult result, const char* file, int line);

}  // namespace aperture::vk

#define VK_CHECK(call)                                                         \
    do {                                                                       \
        VkResult vkCheckResult_ = (call);                                      \
        if (vkCheckResult_ != VK_SUCCESS) {                                    \
            ::aperture::vk::FailVk(#call, vkCheckResult_, __FILE__, __LINE__); \
        }                                                                      \
    } while (0)
