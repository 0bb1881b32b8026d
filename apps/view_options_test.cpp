#include "apps/view_options.h"

#include <gtest/gtest.h>

namespace aperture::viewer {
namespace {

TEST(ViewOptions, OwnFlagsAndSharedRenderFlags) {
    const ViewOptions o =
        ParseViewOptions({"scene.txt", "--exposure", "-1.5", "--spp", "16", "--batch-spp", "4",
                          "--script", "wait-spp 16; quit", "--res", "64x32", "--integrator",
                          "direct", "--no-dof", "--save-prefix", "out/v"});
    EXPECT_EQ(o.render.scene, "scene.txt");
    EXPECT_FLOAT_EQ(o.exposure, -1.5f);
    EXPECT_EQ(*o.render.spp, 16);
    EXPECT_EQ(o.batchSpp, 4);
    EXPECT_EQ(o.script, "wait-spp 16; quit");
    EXPECT_EQ(*o.render.width, 64);
    EXPECT_EQ(o.render.integrator, gpu::kIntegratorDirect);
    EXPECT_FALSE(o.dof);
    EXPECT_EQ(o.savePrefix, "out/v");
}

TEST(ViewOptions, RejectsRenderOnlyAndBadFlags) {
    using Args = std::vector<std::string>;
    for (const Args& bad :
         {Args{"s.txt", "-o", "x.exr"}, Args{"s.txt", "--time-limit", "3"},
          Args{"s.txt", "--stats", "a.json"}, Args{"s.txt", "--exposure", "bright"},
          Args{"s.txt", "--batch-spp", "0"}, Args{"s.txt", "--script-file", "/no/such"},
          Args{"--exposure", "1"}, Args{"s.txt", "--frobnicate"}, Args{"s.txt", "--script", "jump"},
          Args{"s.txt", "--spp", "8", "--script", "wait-spp 9"}, Args{"s.txt", "--adaptive"}}) {
        EXPECT_THROW(ParseViewOptions(bad), UsageError) << bad.back();
    }
    try {
        ParseViewOptions({"s.txt", "--adaptive"});
    } catch (const UsageError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "--adaptive is an option of aperture render; aperture view adds batches of "
                  "every pixel alike, while its counts need the whole budget first");
    }
}

// The view shares render's option table and checks (render_options.cpp): the variant flags work
// where the integrator supports them, else the same error naming both flags; --devices is render's
// only.
TEST(ViewOptions, VariantFlagsAreCheckedAsForRender) {
    using Args = std::vector<std::string>;
    const ViewOptions w = ParseViewOptions({"s.txt", "--integrator-impl", "wavefront",
                                            "--compaction", "scan", "--material-sort", "bin"});
    EXPECT_EQ(w.render.renderer, RendererKind::Wavefront);
    EXPECT_EQ(*w.render.compaction, gpu::kCompactionScan);
    EXPECT_EQ(w.render.materialSort, gpu::kMaterialSortBin);
    const ViewOptions m = ParseViewOptions({"s.txt", "--kernel", "generic", "--geometry", "uniform",
                                            "--regenerate", "on", "--motion-blur", "--dry-run"});
    EXPECT_EQ(m.render.kernel, KernelChoice::Generic);
    EXPECT_EQ(m.render.geometry, GeometryPlacement::Uniform);
    EXPECT_EQ(m.render.regenerate, RegenerateChoice::On);
    EXPECT_TRUE(m.render.motionBlur);
    EXPECT_TRUE(m.render.dryRun);

    auto error = [](const Args& args) -> std::string {
        try {
            ParseViewOptions(args);
        } catch (const UsageError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_EQ(error({"s.txt", "--compaction", "atomic"}),
              "--compaction atomic does not work with --renderer megakernel (the default): "
              "the megakernel "
              "renderer does not support it");
    EXPECT_EQ(error({"s.txt", "--integrator-impl", "wavefront", "--regenerate", "on"}),
              "--regenerate on does not work with --renderer wavefront: the wavefront "
              "renderer does not "
              "support it");
    EXPECT_EQ(error({"s.txt", "--material-sort", "bin"}),
              "--material-sort bin does not work with --renderer megakernel (the default): "
              "the megakernel "
              "renderer does not support it");
    EXPECT_EQ(
        error({"s.txt", "--devices", "0,0"}),
        "--devices is an option of aperture render; aperture view renders on the one device it "
        "presents on (--device)");
    EXPECT_EQ(error({"s.txt", "--deterministic"}),
              "--deterministic is an option of aperture render; aperture view renders on the one "
              "device it presents on (--device)");
}

}  // namespace
}  // namespace aperture::viewer
