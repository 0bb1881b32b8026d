// Every combination of an integrator-selecting flag with a variant flag: it parses, or it is a
// usage error naming both flags. The expected table is written out here, not read from
// RendererSupport, so teaching an integrator a feature changes this test on purpose.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "apps/options.h"
#include "tracer/kernels/sampler_choice.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"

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
    RendererKind kind;
};

const std::vector<Selector>& Selectors() {
    static const std::vector<Selector> selectors = {
        {{}, "--renderer megakernel (the default)", RendererKind::Megakernel},
        {{"--integrator-impl", "megakernel"},
         "--renderer megakernel (the default)",
         RendererKind::Megakernel},
        {{"--integrator-impl", "wavefront"}, "--renderer wavefront", RendererKind::Wavefront},
        {{"--renderer", "wavefront"}, "--renderer wavefront", RendererKind::Wavefront},
        // Several devices run the renderer the flags select, with its table.
        {{"--devices", "0,0"}, "--renderer megakernel (the default)", RendererKind::Megakernel},
        {{"--devices", "0,0", "--renderer", "wavefront"},
         "--renderer wavefront",
         RendererKind::Wavefront},
    };
    return selectors;
}

// Variant flags with a value that asks for something, and which renderers accept them:
// M megakernel, W wavefront (MegakernelSupport, WavefrontSupport in tracer/renderers/).
const std::vector<std::pair<Args, std::string>>& Variants() {
    static const std::vector<std::pair<Args, std::string>> variants = {
        {{"--kernel", "generic"}, "MW"},     {{"--kernel", "specialized"}, "MW"},
        {{"--kernel", "baked"}, "MW"},       {{"--geometry", "storage"}, "MW"},
        {{"--geometry", "uniform"}, "MW"},   {{"--geometry", "shared"}, "MW"},
        {{"--regenerate", "on"}, "M"},       {{"--regenerate", "off"}, "M"},
        {{"--compaction", "none"}, "W"},     {{"--compaction", "atomic"}, "W"},
        {{"--compaction", "subgroup"}, "W"}, {{"--compaction", "scan"}, "W"},
        {{"--material-sort", "bin"}, "W"},   {{"--path-slots", "4096"}, "W"},
        {{"--motion-blur"}, "MW"},           {{"--sampler", "stratified"}, "MW"},
        {{"--sampler", "sobol"}, "MW"},      {{"--light-sampling", "solid-angle"}, "MW"},
    };
    return variants;
}

char Letter(RendererKind kind) {
    return kind == RendererKind::Megakernel ? 'M' : 'W';
}

TEST(FlagChecks, EveryVariantFlagWithEveryRenderer) {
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
                                     RendererKindName(s.kind) + " renderer does not support it")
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
        EXPECT_EQ(ParseRenderOptions(args).renderer, s.kind);
    }
}

TEST(FlagChecks, FlagsThatOnlyWorkTogether) {
    const std::map<Args, std::string> errors = {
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
          Args{"--devices", "0,1", "--renderer", "wavefront", "--compaction", "scan"},
          Args{"--integrator-impl", "wavefront", "--integrator", "direct", "--time-limit", "1"}}) {
        EXPECT_EQ(Error(Join({"s.txt"}, ok)), "") << ::testing::PrintToString(ok);
    }
}

// --adaptive is not in Variants(): the megakernel has it on one device only, so it fails with
// the --devices selectors for a reason of its own (a rule, not the renderer's table).
TEST(FlagChecks, AdaptiveWantsTheMegakernelOneDeviceIndependentSamplesAndABudget) {
    const std::map<Args, std::string> errors = {
        {{"--renderer", "wavefront"},
         "--adaptive does not work with --renderer wavefront: the wavefront renderer does not "
         "support it"},
        {{"--devices", "0,0", "--renderer", "wavefront"},
         "--adaptive does not work with --renderer wavefront: the wavefront renderer does not "
         "support it"},
        {{"--devices", "0,0"},
         "--adaptive does not work with --devices: the pilot's counts are for the whole image "
         "on one device"},
        {{"--time-limit", "5"},
         "--adaptive does not work with --time-limit: the counts are fixed for the --spp "
         "budget"},
        {{"--sampler", "stratified"},
         "--adaptive does not work with --sampler stratified: its samples of a pixel are not "
         "independent, so the pilot's variance is no estimate and counts chosen from it bias "
         "the rest; use independent"},
        {{"--sampler", "sobol"},
         "--adaptive does not work with --sampler sobol: its samples of a pixel are not "
         "independent, so the pilot's variance is no estimate and counts chosen from it bias "
         "the rest; use independent"},
        {{"--spp", "3"}, "--adaptive needs --spp 4 or more (a pilot of 2 and the rest), got 3"},
    };
    for (const auto& [args, message] : errors) {
        EXPECT_EQ(Error(Join({"s.txt", "--adaptive"}, args)), message)
            << ::testing::PrintToString(args);
    }
    for (const Args& ok : {Args{}, Args{"--spp", "4"}, Args{"--sampler", "independent"},
                           Args{"--light-sampling", "solid-angle", "--kernel", "baked"},
                           Args{"--regenerate", "on", "--integrator", "direct"}}) {
        EXPECT_EQ(Error(Join({"s.txt", "--adaptive"}, ok)), "") << ::testing::PrintToString(ok);
    }
    EXPECT_TRUE(ParseRenderOptions({"s.txt", "--adaptive"}).adaptive);
    EXPECT_FALSE(ParseRenderOptions({"s.txt"}).adaptive);
}

TEST(FlagChecks, DryRunParsesWithEveryRenderer) {
    for (const Selector& s : Selectors()) {
        EXPECT_TRUE(ParseRenderOptions(Join({"s.txt", "--dry-run"}, s.args)).dryRun);
    }
    EXPECT_FALSE(ParseRenderOptions({"s.txt"}).dryRun);
}

// Each option is written once, in the table: the usage text lists every flag, every choice's
// names and its default from it; --dry-run parses every name to the value the shaders take.
TEST(RenderOptionTable, UsageDryRunAndShaderValuesAgree) {
    const std::string usage = RenderUsage();
    RenderOptions unused;
    for (const Option& o : RenderOptionTable(unused))
        EXPECT_NE(usage.find(o.flag + (o.metavar.empty() ? "" : " " + o.metavar)),
                  std::string::npos)
            << o.flag;
    const auto checkChoices = [&](const auto& choices, const std::string& flag, const Args& with,
                                  auto field, uint32_t count) {
        std::set<uint32_t> seen;
        EXPECT_NE(usage.find("choices: " + JoinChoiceNames(choices)), std::string::npos) << flag;
        for (const auto& [name, value] : choices) {
            const RenderOptions o = ParseRenderOptions(
                Join(Join({"s.txt", "--dry-run"}, with), {flag, std::string(name)}));
            EXPECT_EQ(uint32_t(field(o)), uint32_t(value)) << flag << " " << name;
            EXPECT_LT(uint32_t(value), count) << flag << " " << name;  // a shader constant
            seen.insert(uint32_t(value));
        }
        EXPECT_EQ(seen.size(), choices.size()) << flag << ": two names for one value";
    };
    const Args wavefront = {"--renderer", "wavefront"};
    checkChoices(
        kCompactionChoices, "--compaction", wavefront,
        [](const RenderOptions& o) { return *o.compaction; }, gpu::kCompactionCount);
    checkChoices(
        kMaterialSortChoices, "--material-sort", wavefront,
        [](const RenderOptions& o) { return o.materialSort; }, gpu::kMaterialSortCount);
    checkChoices(
        kSamplerChoices, "--sampler", {}, [](const RenderOptions& o) { return o.sampler; }, 3u);
    checkChoices(
        kLightSamplingChoices, "--light-sampling", {},
        [](const RenderOptions& o) { return *o.lightSampling; }, gpu::kLightSamplingCount);
    checkChoices(
        kIntegratorChoices, "--integrator", {}, [](const RenderOptions& o) { return o.integrator; },
        2u);
    // The device-dependent defaults are DefaultCompaction's, by name.
    EXPECT_NE(
        usage.find(std::string("(default: ") +
                   CompactionName(DefaultCompaction(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)) +
                   " on GPUs, " + CompactionName(DefaultCompaction(VK_PHYSICAL_DEVICE_TYPE_CPU)) +
                   " on CPU devices)"),
        std::string::npos);
    EXPECT_NE(
        usage.find(std::string("(default: ") +
                   LightSamplingName(DefaultLightSampling(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)) +
                   " on GPUs, " +
                   LightSamplingName(DefaultLightSampling(VK_PHYSICAL_DEVICE_TYPE_CPU)) +
                   " on CPU devices)"),
        std::string::npos);
}

}  // namespace
}  // namespace aperture
