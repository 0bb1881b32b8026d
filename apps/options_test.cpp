#include "apps/options.h"

#include <gtest/gtest.h>

#include "tracer/kernels/sampler_choice.h"

namespace aperture {
namespace {

// The usage error ParseRenderOptions throws for args, or "(no error)".
std::string UsageMessage(const std::vector<std::string>& args) {
    try {
        ParseRenderOptions(args);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(RenderOptions, DefaultsAndValues) {
    const RenderOptions o = ParseRenderOptions({"scene.txt"});
    EXPECT_EQ(o.scene, "scene.txt");
    EXPECT_FALSE(o.spp.has_value());
    EXPECT_FALSE(o.maxDepth.has_value());  // the scene's DEPTH, else kDefaultMaxDepth
    EXPECT_EQ(o.seed, 0u);
    EXPECT_TRUE(o.outputs.empty());

    const RenderOptions p = ParseRenderOptions(
        {"--spp", "64",          "-o",     "a.exr",    "s.txt",        "--output",     "b.png",
         "--res", "320x200",     "--seed", "9",        "--time-limit", "2.5",          "--frame",
         "1",     "--max-depth", "0",      "--strict", "--quiet",      "--integrator", "direct"});
    EXPECT_EQ(*p.spp, 64);
    EXPECT_EQ(p.outputs, (std::vector<std::string>{"a.exr", "b.png"}));
    EXPECT_EQ(*p.width, 320);
    EXPECT_EQ(*p.height, 200);
    EXPECT_EQ(p.seed, 9u);
    EXPECT_DOUBLE_EQ(p.timeLimit, 2.5);
    EXPECT_FALSE(p.batchSeconds.has_value());
    EXPECT_DOUBLE_EQ(*ParseRenderOptions({"s.txt", "--batch-seconds", "1e6"}).batchSeconds, 1e6);
    EXPECT_EQ(*p.frame, 1);
    EXPECT_EQ(*p.maxDepth, 0u);
    EXPECT_TRUE(p.strict);
    EXPECT_TRUE(p.quiet);
    EXPECT_EQ(p.integrator, gpu::kIntegratorDirect);
}

TEST(RenderOptions, EditionFlag) {
    EXPECT_EQ(ParseRenderOptions({"s.txt"}).edition, "");
    EXPECT_EQ(ParseRenderOptions({"s.txt", "--edition", "2016"}).edition, "2016");
    EXPECT_EQ(ParseRenderOptions({"s.txt", "--edition", "json"}).edition, "json");
}

TEST(RenderOptions, SamplerAndLightSamplingFlags) {
    const RenderOptions d = ParseRenderOptions({"s.txt"});
    EXPECT_EQ(d.sampler, gpu::kSamplerIndependent);
    EXPECT_FALSE(d.lightSampling.has_value()) << "left out: the device's default";
    for (const auto& [name, value] : kSamplerChoices) {
        EXPECT_EQ(ParseRenderOptions({"s.txt", "--sampler", std::string(name)}).sampler, value);
    }
    EXPECT_EQ(*ParseRenderOptions({"s.txt", "--light-sampling", "solid-angle"}).lightSampling,
              gpu::kLightSamplingSolidAngle);
    EXPECT_EQ(UsageMessage({"s.txt", "--sampler", "halton"}),
              "--sampler expects independent, stratified or sobol, got 'halton'");
    EXPECT_EQ(UsageMessage({"s.txt", "--light-sampling", "cone"}),
              "--light-sampling expects area, solid-angle or mixed, got 'cone'");
    EXPECT_EQ(UsageMessage({"s.txt", "--sampler"}), "--sampler needs a value (NAME)");
    // The wavefront shares the megakernel's path step, samplers included
    // (render_option_checks_test.cpp holds the table of which integrator takes which flag).
    EXPECT_EQ(UsageMessage({"s.txt", "--integrator-impl", "wavefront", "--sampler", "sobol"}),
              "(no error)");
    EXPECT_EQ(UsageMessage(
                  {"s.txt", "--integrator-impl", "wavefront", "--light-sampling", "solid-angle"}),
              "(no error)");
    EXPECT_EQ(UsageMessage({"s.txt", "--integrator-impl", "wavefront", "--sampler", "independent"}),
              "(no error)");
}

TEST(RenderOptions, GeometryPlacementFlag) {
    EXPECT_FALSE(ParseRenderOptions({"s.txt"}).geometry.has_value());
    EXPECT_FALSE(ParseRenderOptions({"s.txt", "--geometry", "auto"}).geometry.has_value());
    for (const auto& [name, value] : kGeometryPlacementChoices) {
        EXPECT_EQ(*ParseRenderOptions({"s.txt", "--geometry", std::string(name)}).geometry, value);
    }
    EXPECT_EQ(UsageMessage({"s.txt", "--geometry", "global"}),
              "--geometry expects auto, storage, uniform or shared, got 'global'");
    EXPECT_EQ(UsageMessage({"s.txt", "--geometry"}), "--geometry needs a value (WHERE)");
    // The wavefront's kernels are built as the megakernel's, placement included.
    EXPECT_EQ(
        ParseRenderOptions({"s.txt", "--geometry", "shared", "--integrator-impl", "wavefront"})
            .geometry,
        GeometryPlacement::Shared);
    EXPECT_FALSE(ParseRenderOptions({"s.txt", "--integrator-impl", "wavefront"}).geometry);
}

TEST(RenderOptions, RegenerateFlag) {
    EXPECT_EQ(ParseRenderOptions({"s.txt"}).regenerate, RegenerateChoice::Auto);
    for (const auto& [name, value] : kRegenerateChoices) {
        EXPECT_EQ(ParseRenderOptions({"s.txt", "--regenerate", std::string(name)}).regenerate,
                  value);
    }
    EXPECT_EQ(UsageMessage({"s.txt", "--regenerate", "yes"}),
              "--regenerate expects auto, on or off, got 'yes'");
    EXPECT_EQ(UsageMessage({"s.txt", "--regenerate"}), "--regenerate needs a value (WHEN)");
    EXPECT_EQ(UsageMessage({"s.txt", "--regenerate", "on", "--integrator-impl", "wavefront"}),
              "--regenerate on does not work with --renderer wavefront: the wavefront renderer "
              "does not support it");
}

TEST(RenderOptions, BadValuesAreUsageErrors) {
    const std::vector<std::vector<std::string>> bad = {
        {},                                 // no scene
        {"a.txt", "b.txt"},                 // two scenes
        {"s.txt", "--spp"},                 // missing value
        {"s.txt", "--spp", "0"},            // not positive
        {"s.txt", "--spp", "12x"},          // trailing junk
        {"s.txt", "--res", "800"},          // no x
        {"s.txt", "--res", "0x10"},         // zero width
        {"s.txt", "--max-depth", "65"},     // over the shader's limit
        {"s.txt", "--time-limit", "-1"},    // negative
        {"s.txt", "--time-limit", "soon"},  // not a number
        {"s.txt", "--batch-seconds", "0"},  // not positive
        {"s.txt", "--seed", "-3"},          // negative seed
        {"s.txt", "--bogus"},               // unknown flag
        {"s.txt", "--integrator", "bdpt"},  // no such integrator
        {"s.txt", "--edition", "2012"},     // before the format
        {"s.txt", "--edition"},             // missing value
    };
    for (const auto& args : bad) {
        EXPECT_THROW(ParseRenderOptions(args), UsageError) << ::testing::PrintToString(args);
    }
}

TEST(RenderOptions, CompactionIsUnsetUnlessGiven) {
    EXPECT_FALSE(
        ParseRenderOptions({"s.txt", "--integrator-impl", "wavefront"}).compaction.has_value());
    EXPECT_EQ(
        *ParseRenderOptions({"s.txt", "--integrator-impl", "wavefront", "--compaction", "scan"})
             .compaction,
        gpu::kCompactionScan);
    EXPECT_EQ(UsageMessage({"s.txt", "--integrator-impl", "wavefront", "--compaction", "sorted"}),
              "--compaction expects none, atomic, subgroup or scan, got 'sorted'");
}

TEST(RenderOptions, PathSlotsFlag) {
    EXPECT_EQ(ParseRenderOptions({"s.txt"}).pathSlots, 0u);
    EXPECT_EQ(
        ParseRenderOptions({"s.txt", "--integrator-impl", "wavefront", "--path-slots", "4096"})
            .pathSlots,
        4096u);
    EXPECT_THROW(ParseRenderOptions({"s.txt", "--path-slots", "4096"}), UsageError);
    EXPECT_THROW(
        ParseRenderOptions({"s.txt", "--integrator-impl", "wavefront", "--path-slots", "0"}),
        UsageError);
}

TEST(RenderOptions, MaterialSortFlag) {
    EXPECT_EQ(ParseRenderOptions({"s.txt"}).materialSort, gpu::kMaterialSortOff);
    EXPECT_EQ(
        ParseRenderOptions({"s.txt", "--integrator-impl", "wavefront", "--material-sort", "bin"})
            .materialSort,
        gpu::kMaterialSortBin);
    const std::vector<std::vector<std::string>> bad = {
        {"s.txt", "--integrator-impl", "wavefront", "--material-sort", "sort"},
        {"s.txt", "--material-sort", "bin"},  // the megakernel has no queue to sort
        {"s.txt", "--integrator-impl", "wavefront", "--compaction", "none", "--material-sort",
         "bin"},
    };
    for (const auto& args : bad) {
        EXPECT_THROW(ParseRenderOptions(args), UsageError) << ::testing::PrintToString(args);
    }
}

}  // namespace
}  // namespace aperture
