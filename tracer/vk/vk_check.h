// Always-on checking of Vulkan results: a failed call names itself, the source line and the
// VkResult, then aborts (a GPU error mid-render is not recoverable here).
#pragma once

#include <volk.h>

namespace aperture::vk {

const char* ResultName(VkResult result);
[[noreturn]] void FailVk(const char* call, VkResult result, const char* file, int line);

}  // namespace aperture::vk

#define VK_CHECK(call)                                                        \
    do {                                                                      \
        VkResult vkCheckResult_ = (call);                                     \
        if (vkCheckResult_ != VK_SUCCESS) {                                   \
            ::aperture::vk::FailVk(#call, vkCheckResult_, __FILE__, __LINE__); \
        }                                                                     \
    } while (0)
