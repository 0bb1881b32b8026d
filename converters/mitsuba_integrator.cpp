#include "converters/mitsuba_integrator.h"

namespace aperture {

bool IsChromaticMedium(const MappedMaterial& m) {
    // sigma_s is one value for all channels, so the extinction sigma_a + sigma_s and the
    // albedo sigma_s / sigma_t are grey exactly when sigma_a is.
    return m.sigmaA.r != m.sigmaA.g || m.sigmaA.g != m.sigmaA.b;
}

MitsubaIntegrator ChooseMitsubaIntegrator(const std::vector<MappedMaterial>& wornMedia) {
    if (wornMedia.empty())
        return {"path", "path (no object wears a medium)"};
    for (const MappedMaterial& m : wornMedia) {
        if (IsChromaticMedium(m)) {
            return {"volpathmis",
                    "volpathmis (a medium's coefficients differ between channels: volpath's "
                    "one-channel distance sampling does not converge where a channel is nearly "
                    "opaque)"};
        }
    }
    return {"volpath", "volpath (every medium is grey)"};
}

}  // namespace aperture
