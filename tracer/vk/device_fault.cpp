#include "tracer/vk/device_fault.h"

#include <cstdlib>
#include <mutex>
#include <string_view>

namespace aperture::vk {
namespace {

struct Injection {
    int64_t allocAt = 0;   // fail this allocation (1-based); 0: never
    int64_t submitAt = 0;  // fail this submit and every later one; 0: never
    uint64_t bufferLimit = 0;
    int64_t allocs = 0;
    int64_t submits = 0;
};

std::mutex gMutex;
bool gRead = false;
Injection gInjection;

Injection Parse(std::string_view spec) {
    Injection in;
    while (!spec.empty()) {
        const size_t comma = spec.find(',');
        const std::string_view item = spec.substr(0, comma);
        spec = comma == std::string_view::npos ? std::string_view() : spec.substr(comma + 1);
        const size_t colon = item.find(':');
        const std::string name(item.substr(0, colon));
        const std::string value(colon == std::string_view::npos ? "" : item.substr(colon + 1));
        char* end = nullptr;
        const unsigned long long n = std::strtoull(value.c_str(), &end, 10);
        if (value.empty() || *end != '\0' || n == 0 ||
            (name != "alloc" && name != "submit" && name != "max-storage-buffer"))
            throw std::runtime_error("APERTURE_INJECT_FAULT: cannot read '" + std::string(item) +
                                     "' (expected alloc:N, submit:N or max-storage-buffer:BYTES)");
        if (name == "alloc")
            in.allocAt = int64_t(n);
        if (name == "submit")
            in.submitAt = int64_t(n);
        if (name == "max-storage-buffer")
            in.bufferLimit = n;
    }
    return in;
}

// Caller holds gMutex.
Injection& Current() {
    if (!gRead) {
        gRead = true;
        if (const char* env = std::getenv("APERTURE_INJECT_FAULT"))
            gInjection = Parse(env);
    }
    return gInjection;
}

}  // namespace

bool IsDeviceFault(VkResult result) {
    return result == VK_ERROR_DEVICE_LOST || result == VK_ERROR_OUT_OF_DEVICE_MEMORY ||
           result == VK_ERROR_OUT_OF_HOST_MEMORY;
}

void InjectFaults(const std::string& spec) {
    const Injection parsed = Parse(spec);
    std::lock_guard lock(gMutex);
    gRead = true;
    gInjection = parsed;
}

VkResult InjectedFault(FaultSite site) {
    std::lock_guard lock(gMutex);
    Injection& in = Current();
    if (site == FaultSite::Alloc) {
        ++in.allocs;
        return in.allocs == in.allocAt ? VK_ERROR_OUT_OF_DEVICE_MEMORY : VK_SUCCESS;
    }
    ++in.submits;
    return in.submitAt > 0 && in.submits >= in.submitAt ? VK_ERROR_DEVICE_LOST : VK_SUCCESS;
}

uint64_t InjectedStorageBufferLimit() {
    std::lock_guard lock(gMutex);
    return Current().bufferLimit;
}

}  // namespace aperture::vk
