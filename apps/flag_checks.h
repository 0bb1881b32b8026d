// Every combination of `aperture render`'s (and `view`'s) flags either works or is a usage
// error naming both flags: the variant flags against what the chosen integrator supports
// (IntegratorSupport, tracer/render/integrator.h, one table per integrator), and the flags
// that only mean something together (--devices, --deterministic, --chunk-spp, ...).
#pragma once

#include "apps/options.h"
#include "tracer/integrators/integrator_factory.h"

namespace aperture {

/// The integrator the flags select: --integrator-impl wavefront, else the megakernel on
/// several devices with --devices, else the megakernel.
IntegratorKind IntegratorKindFor(const RenderOptions& o);

/// The flag that selects `kind`, as an error message names it: "--integrator-impl wavefront",
/// "--devices", "--integrator-impl megakernel (the default)".
std::string IntegratorFlag(IntegratorKind kind);

/// Throws UsageError naming both flags of the first combination that does not work.
void CheckFlagCombinations(const RenderOptions& o);

}  // namespace aperture
