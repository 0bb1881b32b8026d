// Every combination of an integrator-selecting flag with a variant flag: it parses, or it is a
// usage error naming both flags. The expected table is written out here, not read from
// IntegratorSupport, so teaching an integrator a feature changes this test on purpose.
#include "apps/flag_checks.h"

#include <gtest/gtest.h>

#include <map>

namespace aperture {
namespace {

using Args = std::vector<std::string>;

// The usage error ParseRenderOptions throws for args, or "" when they parse.
std::string Error(const Args& args) {
    try {
        ParseRenderOptions(args);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

Args Join(Args a, const Args& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

struct Selector {
    Args args;
    std::string flag;  // how errors name it
    IntegratorKind kind;
};

const std::vector<Selector>& Selectors() {
    static const std::vector<Selector> selectors = {
        {{}, "--integrator-impl megakernel (the default)", IntegratorKind::Megakernel},
        {{"--integrator-impl", "megakernel"},
         "--integrator-impl megakernel (the default)",
         IntegratorKind::Megakernel},
        {{"--integrator-impl", "wavefront"},
         "--integrator-impl wavefront",
         IntegratorKind::Wavefront},
        {{"--devices", "0,0"}, "--devices", IntegratorKind::MultiDevice},
    };
    return selectors;
}

// Variant flags with a value that asks for something, and which kinds accept them:
// M megakernel, W wavefront, D multi-device (IntegratorSupport in tracer/render/*_integrator.cpp).
const std::vector<std::pair<Args, std::string>>& Variants() {
    static const std::vector<std::pair<Args, std::string>> variants = {
        {{"--kernel", "generic"}, "MWD"},    {{"--kernel", "specialized"}, "MWD"},
        {{"--kernel", "baked"}, "MWD"},      {{"--geometry", "storage"}, "MWD"},
        {{"--geometry", "uniform"}, "MWD"},  {{"--geometry", "shared"}, "MWD"},
        {{"--regenerate", "on"}, "MD"},      {{"--regenerate", "off"}, "MD"},
        {{"--compaction", "none"}, "W"},     {{"--compaction", "atomic"}, "W"},
        {{"--compaction", "subgroup"}, "W"}, {{"--compaction", "scan"}, "W"},
        {{"--material-sort", "bin"}, "W"},   {{"--path-slots", "4096"}, "W"},
        {{"--motion-blur"}, "MWD"},          {{"--sampler", "stratified"}, "MWD"},
        {{"--sampler", "sobol"}, "MWD"},     {{"--light-sampling", "solid-angle"}, "MWD"},
    };
    return variants;
}

char Letter(IntegratorKind kind) {
    return kind == IntegratorKind::Megakernel ? 'M' : kind == IntegratorKind::Wavefront ? 'W' : 'D';
}

TEST(FlagChecks, EveryVariantFlagWithEveryIntegrator) {
    for (const Selector& s : Selectors()) {
        for (const auto& [variant, accepted] : Variants()) {
            const Args args = Join(Join({"s.txt"}, s.args), variant);
            const std::string error = Error(args);
            std::string shown = variant[0];
            if (variant.size() > 1)
                shown += " " + variant[1];
            if (accepted.find(Letter(s.kind)) != std::string::npos) {
                EXPECT_EQ(error, "") << ::testing::PrintToString(args);
            } else {
                EXPECT_EQ(error, shown + " does not work with " + s.flag + ": the " +
                                     IntegratorKindName(s.kind) + " integrator does not support it")
                    << ::testing::PrintToString(args);
            }
        }
    }
}

TEST(FlagChecks, DefaultValuesAskForNothingAndWorkEverywhere) {
    for (const Selector& s : Selectors()) {
        const Args args =
            Join(Join({"s.txt"}, s.args), {"--kernel", "auto", "--geometry", "auto", "--regenerate",
                                           "auto", "--material-sort", "off", "--sampler",
                                           "independent", "--light-sampling", "area"});
        EXPECT_EQ(Error(args), "") << ::testing::PrintToString(args);
        EXPECT_EQ(IntegratorKindFor(ParseRenderOptions(args)), s.kind);
    }
}

TEST(FlagChecks, FlagsThatOnlyWorkTogether) {
    const std::map<Args, std::string> errors = {
        {{"--integrator-impl", "wavefront", "--devices", "0,1"},
         "--devices does not work with --integrator-impl wavefront: only the megakernel renders on "
         "several devices"},
        {{"--integrator-impl", "wavefront", "--compaction", "none", "--material-sort", "bin"},
         "--material-sort bin does not work with --compaction none: it sorts the queue of live "
         "paths, which "
         "--compaction none does not build; use atomic, subgroup or scan"},
        {{"--devices", "0,1", "--device", "0"},
         "--device does not work with --devices: give one device or a list"},
        {{"--deterministic"},
         "--deterministic needs --devices (a one-device render is always deterministic)"},
        {{"--chunk-spp", "4"},
         "--chunk-spp needs --devices (a one-device render is always deterministic)"},
        {{"--devices", "0,1", "--chunk-spp", "4"},
         "--chunk-spp needs --deterministic (otherwise chunks are sized by measured speed)"},
    };
    for (const auto& [args, message] : errors) {
        EXPECT_EQ(Error(Join({"s.txt"}, args)), message) << ::testing::PrintToString(args);
    }
    for (const Args& ok :
         {Args{"--integrator-impl", "wavefront", "--compaction", "scan", "--material-sort", "bin"},
          Args{"--devices", "0,1", "--deterministic", "--chunk-spp", "4"},
          Args{"--devices", "all", "--kernel", "baked", "--motion-blur"},
          Args{"--integrator-impl", "wavefront", "--integrator", "direct", "--time-limit", "1"}}) {
        EXPECT_EQ(Error(Join({"s.txt"}, ok)), "") << ::testing::PrintToString(ok);
    }
}

TEST(FlagChecks, DryRunParsesWithEveryIntegrator) {
    for (const Selector& s : Selectors()) {
        EXPECT_TRUE(ParseRenderOptions(Join({"s.txt", "--dry-run"}, s.args)).dryRun);
    }
    EXPECT_FALSE(ParseRenderOptions({"s.txt"}).dryRun);
}

}  // namespace
}  // namespace aperture
