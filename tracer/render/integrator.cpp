#include "tracer/render/integrator.h"

#include <string>

namespace aperture {

const char* IntegratorKindName(IntegratorKind kind) {
    switch (kind) {
        case IntegratorKind::Megakernel:
            return "megakernel";
        case IntegratorKind::Wavefront:
            return "wavefront";
        case IntegratorKind::MultiDevice:
            return "multi-device";
    }
    return "?";
}

}  // namespace aperture
