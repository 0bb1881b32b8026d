#include "tracer/viewer/script.h"

#include <gtest/gtest.h>

namespace aperture::viewer {
namespace {

using K = ScriptStep::Kind;

TEST(Script, ParsesStepsCommentsAndSeparators) {
    const auto steps = ParseScript(
        "wait 1.5; wait-spp 16\nkey s # save\n  orbit 10 -5;pan 1 2;zoom -1;"
        "save a.exr; capture b.ppm;;\nquit");
    ASSERT_EQ(steps.size(), 9u);
    EXPECT_EQ(steps[0].kind, K::Wait);
    EXPECT_DOUBLE_EQ(steps[0].a, 1.5);
    EXPECT_EQ(steps[1].kind, K::WaitSpp);
    EXPECT_EQ(steps[2].kind, K::Key);
    EXPECT_EQ(steps[2].text, "s");
    EXPECT_EQ(steps[3].kind, K::Orbit);
    EXPECT_DOUBLE_EQ(steps[3].b, -5.0);
    EXPECT_EQ(steps[5].kind, K::Zoom);
    EXPECT_EQ(steps[6].text, "a.exr");
    EXPECT_EQ(steps[7].kind, K::Capture);
    EXPECT_EQ(steps[8].kind, K::Quit);
}

TEST(Script, ErrorsNameTheStep) {
    for (const char* bad : {"jump", "wait", "wait x", "key sq", "orbit 1", "save", "quit now",
                            "wait -1", "wait-size 3"}) {
        try {
            ParseScript(std::string("wait 0; ") + bad);
            ADD_FAILURE() << bad;
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
        }
    }
}

TEST(ScriptPlayer, WaitsForTheShownSize) {
    ScriptPlayer p(ParseScript("wait-size 200 100; quit"));
    EXPECT_FALSE(p.Next(0.0, 0, 128, 128));
    EXPECT_FALSE(p.Next(0.0, 0, 200, 128));
    const auto s = p.Next(0.0, 0, 200, 100);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->kind, K::Quit);
}

TEST(ScriptPlayer, WaitsForTimeAndSamples) {
    ScriptPlayer p(ParseScript("wait 2; key i; wait-spp 8; save x.exr; quit"));
    EXPECT_FALSE(p.Next(10.0, 0));  // the wait starts now
    EXPECT_FALSE(p.Next(11.9, 0));
    auto s = p.Next(12.0, 0);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->kind, K::Key);
    EXPECT_FALSE(p.Next(12.0, 4));
    EXPECT_TRUE(p.WaitingForSamples());
    s = p.Next(12.0, 8);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->kind, K::Save);
    s = p.Next(12.0, 8);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->kind, K::Quit);
    EXPECT_TRUE(p.Done());
    EXPECT_FALSE(p.Next(13.0, 8));
}

}  // namespace
}  // namespace aperture::viewer
