// The Vulkan failures a render ends on cleanly instead of aborting: a lost device, memory that
// ran out, and buffers past the device's limits. DeviceFault carries the VkResult so the batch
// loop can keep what it accumulated (MegakernelRenderer's host checkpoint) and the render command
// can say what happened. A test-only injection hook makes these happen on any driver (lavapipe).
#pragma once

#include <volk.h>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace aperture::vk {

/// VK_ERROR_DEVICE_LOST, VK_ERROR_OUT_OF_DEVICE_MEMORY or VK_ERROR_OUT_OF_HOST_MEMORY from a
/// Vulkan call; what() names the call and the result.
class DeviceFault : public std::runtime_error {
public:
    DeviceFault(const std::string& message, VkResult result)
        : std::runtime_error(message), result_(result) {}
    VkResult Result() const { return result_; }

private:
    VkResult result_;
};

/// A buffer or image larger than the device allows; what() names the limit and both sizes.
class DeviceLimitError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// True for the results VK_CHECK throws DeviceFault for (the others are programming errors).
bool IsDeviceFault(VkResult result);

// ---- Fault injection (tests only) ------------------------------------------------------------
// APERTURE_INJECT_FAULT, read once at the first Vulkan allocation or submit, is a comma-separated
// list of
//   alloc:N       the N-th vkAllocateMemory from then on returns VK_ERROR_OUT_OF_DEVICE_MEMORY
//   submit:N      the N-th Context::Submit returns VK_ERROR_DEVICE_LOST from its wait, and so
//                 does every submit after it (a lost device stays lost)
//   max-storage-buffer:B  storage buffers are checked against B bytes instead of the
//                 device's maxStorageBufferRange (when B is lower)
// InjectFaults() sets the same from code (and resets the counters); "" turns injection off.
void InjectFaults(const std::string& spec);

enum class FaultSite { Alloc, Submit };
/// VK_SUCCESS, or the injected failure for this call of `site` (counts the call).
VkResult InjectedFault(FaultSite site);
/// The injected maxStorageBufferRange in bytes, or 0 when none is set.
uint64_t InjectedStorageBufferLimit();

}  // namespace aperture::vk
