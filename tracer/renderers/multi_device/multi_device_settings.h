// The multi-device renderer's schedule (device_scheduler.h explains both schedules), apart
// from the renderer so that the integrator factory's config need not include it.
#pragma once

#include <cstdint>
#include <string>

namespace aperture {

struct MultiDeviceSettings {
    bool deterministic = false;
    int64_t chunkSpp = 0;  // deterministic: samples per chunk; 0 = DefaultChunkSpp(spp)
    // deterministic: chunk k to device k mod N even when the devices are identical (it is
    // automatic when they differ); for tests, and to compare the two assignments.
    bool staticAssignment = false;
    // dynamic: how long a chunk should last; 0 = 4 x RenderSettings::targetBatchSeconds (0.8 s),
    // long enough that a chunk's read-back and merge cost little, while the share cap still
    // shrinks the last chunks so the devices end together.
    double chunkSeconds = 0.0;
};

}  // namespace aperture
