// The device's memory bandwidth as a compute kernel sees it: the yardstick of the wavefront's
// roofline figures (the bytes a stage moves against the time they need). A transfer copy
// (vkCmdCopyBuffer) is no yardstick: on an H100 it ran at 0.85 TB/s, under a third of what
// the kernels' own loads and stores reach.
#pragma once

#include "tracer/vk/context.h"

namespace aperture {

/// Bytes per second read plus written by a compute kernel copying `bytes` bytes between two
/// device-local buffers (the best of three, after one untimed copy), by GPU timestamps where
/// the queue has them, else by the host's clock around the submit. A large copy (hundreds of
/// MiB on a GPU) runs from memory, not from the caches.
double MeasureCopyBandwidth(vk::Context& ctx, VkDeviceSize bytes);

}  // namespace aperture
