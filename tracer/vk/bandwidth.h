// The device's memory bandwidth as a buffer copy sees it: the yardstick of the roofline
// figures (bytes a stage moves against the time they need).
#pragma once

#include "tracer/vk/context.h"

namespace aperture::vk {

/// Bytes per second read plus written by a device-local copy of `bytes` bytes (the best of
/// three, after one untimed copy), by GPU timestamps where the queue has them, else by the
/// host's clock around the submit. A large copy (hundreds of MiB on a GPU) runs from memory,
/// not from the caches.
double MeasureCopyBandwidth(Context& ctx, VkDeviceSize bytes);

}  // namespace aperture::vk
