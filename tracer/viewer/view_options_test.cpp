#include "tracer/viewer/view_options.h"

#include <gtest/gtest.h>

namespace aperture::viewer {
namespace {

TEST(ViewOptions, OwnFlagsAndSharedRenderFlags) {
    const ViewOptions o = ParseViewOptions({"scene.txt", "--exposure", "-1.5", "--spp", "16", "--batch-spp",
                                            "4", "--script", "wait-spp 16; quit", "--res", "64x32",
                                            "--integrator", "direct", "--no-dof", "--save-prefix", "out/v"});
    EXPECT_EQ(o.render.scene, "scene.txt");
    EXPECT_FLOAT_EQ(o.exposure, -1.5f);
    EXPECT_EQ(*o.render.spp, 16);
    EXPECT_EQ(o.batchSpp, 4);
    EXPECT_EQ(o.script, "wait-spp 16; quit");
    EXPECT_EQ(*o.render.width, 64);
    EXPECT_EQ(o.render.integrator, "direct");
    EXPECT_FALSE(o.dof);
    EXPECT_EQ(o.savePrefix, "out/v");
}

TEST(ViewOptions, RejectsRenderOnlyAndBadFlags) {
    using Args = std::vector<std::string>;
    for (const Args& bad : {Args{"s.txt", "-o", "x.exr"}, Args{"s.txt", "--time-limit", "3"},
                            Args{"s.txt", "--stats", "a.json"}, Args{"s.txt", "--exposure", "bright"},
                            Args{"s.txt", "--batch-spp", "0"}, Args{"s.txt", "--script-file", "/no/such"},
                            Args{"--exposure", "1"}, Args{"s.txt", "--frobnicate"},
                            Args{"s.txt", "--script", "jump"},
                            Args{"s.txt", "--spp", "8", "--script", "wait-spp 9"}}) {
        EXPECT_THROW(ParseViewOptions(bad), UsageError) << bad.back();
    }
}

}  // namespace
}  // namespace aperture::viewer
