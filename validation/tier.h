// The validation tiers: CI runs sample counts sized for lavapipe on two cores; the full
// tier (CMake option APERTURE_FULL_VALIDATION=ON, or the environment variable
// APERTURE_FULL_VALIDATION=1 at run time) multiplies them for on-demand and GPU runs.
#pragma once

#include <cstdlib>
#include <cstring>

namespace aperture::validation {

inline bool FullValidation() {
#ifdef APERTURE_FULL_VALIDATION
    return true;
#else
    const char* v = std::getenv("APERTURE_FULL_VALIDATION");
    return v != nullptr && std::strcmp(v, "0") != 0 && v[0] != '\0';
#endif
}

/// ci in the CI tier, full in the full tier.
template <typename T>
T TierValue(T ci, T full) {
    return FullValidation() ? full : ci;
}

}  // namespace aperture::validation
