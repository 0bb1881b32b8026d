#include "tracer/vk/vk_check.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "tracer/vk/device_fault.h"

namespace aperture::vk {

const char* ResultName(VkResult result) {
    switch (result) {
#define APERTURE_RESULT(r) \
    case r:                \
        return #r;
        APERTURE_RESULT(VK_SUCCESS)
        APERTURE_RESULT(VK_NOT_READY)
        APERTURE_RESULT(VK_TIMEOUT)
        APERTURE_RESULT(VK_EVENT_SET)
        APERTURE_RESULT(VK_EVENT_RESET)
        APERTURE_RESULT(VK_INCOMPLETE)
        APERTURE_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        APERTURE_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        APERTURE_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        APERTURE_RESULT(VK_ERROR_DEVICE_LOST)
        APERTURE_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        APERTURE_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        APERTURE_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        APERTURE_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        APERTURE_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        APERTURE_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        APERTURE_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        APERTURE_RESULT(VK_ERROR_FRAGMENTED_POOL)
        APERTURE_RESULT(VK_ERROR_UNKNOWN)
        APERTURE_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        APERTURE_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        APERTURE_RESULT(VK_ERROR_FRAGMENTATION)
        APERTURE_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        APERTURE_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
#undef APERTURE_RESULT
        default:
            return "VkResult(unknown)";
    }
}

void FailVk(const char* call, VkResult result, const char* file, int line) {
    if (IsDeviceFault(result)) {
        const char* what = result == VK_ERROR_DEVICE_LOST
                               ? "the Vulkan device was lost (driver reset, hang or removal)"
                               : "the Vulkan device ran out of memory";
        throw DeviceFault(std::string(what) + ": " + call + " returned " + ResultName(result) +
                              " (" + file + ":" + std::to_string(line) + ")",
                          result);
    }
    std::fprintf(stderr, "%s:%d: %s failed: %s (%d)\n", file, line, call, ResultName(result),
                 int(result));
    std::abort();
}

}  // namespace aperture::vk
