#include "apps/flag_checks.h"

namespace aperture {

IntegratorKind IntegratorKindFor(const RenderOptions& o) {
    if (o.integratorImpl == "wavefront")
        return IntegratorKind::Wavefront;
    return o.devices.empty() ? IntegratorKind::Megakernel : IntegratorKind::MultiDevice;
}

std::string IntegratorFlag(IntegratorKind kind) {
    switch (kind) {
        case IntegratorKind::Megakernel:
            return "--integrator-impl megakernel (the default)";
        case IntegratorKind::Wavefront:
            return "--integrator-impl wavefront";
        case IntegratorKind::MultiDevice:
            return "--devices";
    }
    return "?";
}

void CheckFlagCombinations(const RenderOptions& o) {
    // Several devices run the megakernel: checked first, since the kind is then the wavefront's.
    if (o.integratorImpl == "wavefront" && !o.devices.empty()) {
        throw UsageError(
            "--devices does not work with --integrator-impl wavefront: only the megakernel renders "
            "on several devices");
    }
    const IntegratorKind kind = IntegratorKindFor(o);
    const IntegratorSupport support = SupportOf(kind);
    // Each variant flag at its default asks for nothing and works everywhere; any other value
    // needs the integrator to support it. --compaction has no such value: giving it at all asks.
    auto require = [&](bool supported, bool asked, const std::string& flag) {
        if (asked && !supported) {
            throw UsageError(flag + " does not work with " + IntegratorFlag(kind) + ": the " +
                             IntegratorKindName(kind) + " integrator does not support it");
        }
    };
    require(support.kernelChoice, o.kernel != "auto", "--kernel " + o.kernel);
    require(support.geometryPlacement, o.geometry != "auto", "--geometry " + o.geometry);
    require(support.regenerate, o.regenerate != "auto", "--regenerate " + o.regenerate);
    require(support.compaction, o.compaction.has_value(),
            "--compaction " + o.compaction.value_or(""));
    require(support.materialSort, o.materialSort != "off", "--material-sort " + o.materialSort);
    // The path pool belongs to the wavefront alone, as the material sort does.
    require(support.materialSort, o.pathSlots > 0, "--path-slots " + std::to_string(o.pathSlots));
    require(support.motionBlur, o.motionBlur, "--motion-blur");
    require(support.sampler, o.sampler != "independent", "--sampler " + o.sampler);
    require(support.lightSampling, o.lightSampling != "area",
            "--light-sampling " + o.lightSampling);

    if (o.materialSort != "off" && o.compaction == "none") {
        throw UsageError(
            "--material-sort " + o.materialSort +
            " does not work with --compaction none: it sorts the queue of live paths, which "
            "--compaction none does not build; use atomic, subgroup or scan");
    }
    if (!o.devices.empty() && !o.device.empty()) {
        throw UsageError("--device does not work with --devices: give one device or a list");
    }
    if (o.devices.empty() && (o.deterministic || o.chunkSpp > 0)) {
        throw UsageError(std::string(o.deterministic ? "--deterministic" : "--chunk-spp") +
                         " needs --devices (a one-device render is always deterministic)");
    }
    if (o.chunkSpp > 0 && !o.deterministic) {
        throw UsageError(
            "--chunk-spp needs --deterministic (otherwise chunks are sized by measured speed)");
    }
}

}  // namespace aperture
