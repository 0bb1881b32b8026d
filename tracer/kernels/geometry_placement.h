// Where the megakernel reads shape records and materials from (`--geometry`): storage buffers
// (the default), uniform buffers (fixed-size arrays in std140 blocks) or workgroup shared
// memory staged at the start of every workgroup. A specialization constant selects one, so the
// others compile out (shaders/lib/placement.glsl). A scene that does not fit the chosen
// placement runs with storage instead, and says so: the image never depends on the choice.
#pragma once

#include <volk.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "shaders/shared/gpu_types.h"
#include "tracer/render/render_choices.h"

namespace aperture {

/// Shared memory the megakernel uses besides the placed records: its ray, non-finite and
/// path-length counters (path_trace.comp), plus room for the driver's alignment.
inline constexpr size_t kKernelSharedBytes = 4 * (2 + gpu::kPathLengthBins) + 256;

/// Bytes of shared memory the shared placement needs for these counts (each array at least 1).
size_t SharedPlacementBytes(size_t shapes, size_t materials);

/// Why a scene of `shapes` shape records and `materials` materials cannot use `placement` on
/// a device with these limits (one line, for the fallback notice); empty when it can.
/// Storage always fits.
std::string PlacementMisfit(GeometryPlacement placement, size_t shapes, size_t materials,
                            const VkPhysicalDeviceLimits& limits);

/// `--geometry auto` (the default): uniform buffers on CPU devices when the scene fits them,
/// else storage. On lavapipe storage and shared loads run lane by lane while a uniform load is
/// one gather: same images, 0.49-0.61x the instructions, 1.28x the samples/s of the baked
/// kernel at 800x800 (docs/notes/kernel-builds.md). GPUs keep storage until measured there.
GeometryPlacement AutoPlacement(VkPhysicalDeviceType type, size_t shapes, size_t materials,
                                const VkPhysicalDeviceLimits& limits);

}  // namespace aperture
