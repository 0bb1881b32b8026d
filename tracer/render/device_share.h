// What one device contributed to a render on several (the multi-device integrator), for the
// integrator's report, the log and the stats file.
#pragma once

#include <cstdint>
#include <string>

namespace aperture {

/// What one device contributed.
struct DeviceShare {
    uint32_t index = 0;  // as listed by `aperture list-devices`
    std::string name;
    int64_t spp = 0;  // samples per pixel it rendered
    int chunks = 0;
    double seconds = 0.0;           // busy time: its chunks' wall time, read-back included
    double samplesPerSecond = 0.0;  // spp * pixels / seconds
    uint64_t rays = 0;
};

}  // namespace aperture
