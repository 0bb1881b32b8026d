// The device's memory bandwidth as a compute kernel sees it: the yardstick of the wavefront's
// roofline figures (the bytes a stage moves against the time they need). A transfer copy
// (vkCmdCopyBuffer) is no yardstick: on an H100 it ran at 0.85 TB/s, under a third of what
// the kernels' own loads and stores reach.
#pragma once

#include "tracer/vk/context.h"

namespace aperture {

/// Bytes per second read plus written by a compute kernel copying between two device-local
/// buffers (the best of three, after one untimed copy), by GPU timestamps where the queue has
/// them, else by the host's clock around the submit: 512 MiB on GPUs, large enough to leave
/// the caches, 16 MiB on CPU devices, where the copy costs tens of ms. Costs an allocation of
/// twice that and a few copies: call it where a roofline is reported (the CLI's --stats file,
/// the benchmark rows), not per render.
double MeasureCopyBandwidth(vk::Context& ctx);

}  // namespace aperture
