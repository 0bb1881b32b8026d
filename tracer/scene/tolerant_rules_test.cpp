// Tolerant mode (the default): each value that real files have and the format does not allow
// is repaired with one warning at its FILE:LINE:COL that says what was done; strict mode
// stops there with the error it always gave. Edits of the minimal scene of
// scene_test_util.h, whose line numbers the expectations cite.
#include <gtest/gtest.h>

#include "tracer/scene/parser.h"
#include "tracer/scene/scene_test_util.h"

namespace aperture {
namespace {

using testing_util::FailsAt;
using testing_util::kMinimalScene;
using testing_util::Parse;
using testing_util::WithLine;

constexpr ParseOptions kStrict{.strict = true};

// The scene's warnings, which must be exactly `expected`.
void ExpectWarnings(const Scene& s, const std::vector<std::string>& expected) {
    EXPECT_EQ(s.warnings, expected);
}

TEST(TolerantRules, ProbabilitiesAboveOneAreClamped) {
    const std::string text =
        WithLine(WithLine(kMinimalScene, 6, "REFR 1.5"), 7, "REFRIOR 1.33");  // pr6's REFR 1.5
    const Scene s = Parse(text);
    EXPECT_EQ(s.materials[0].refr, 1.0f);
    EXPECT_EQ(s.materials[0].ior, 1.33f);
    ExpectWarnings(s, {"t.txt:6:6: warning: REFR '1.5' out of range in MATERIAL 0 (expected a "
                       "probability in [0, 1]); clamped to 1 (an error with --strict)"});
    EXPECT_TRUE(FailsAt(text, "6:6",
                        "REFR '1.5' out of range in MATERIAL 0 (expected a probability in [0, 1])",
                        kStrict));
    const Scene negative = Parse(WithLine(kMinimalScene, 5, "REFL -0.25"));
    EXPECT_EQ(negative.materials[0].refl, 0.0f);
    ASSERT_EQ(negative.warnings.size(), 1u);
    EXPECT_NE(negative.warnings[0].find("t.txt:5:6: warning: REFL '-0.25' out of range"),
              std::string::npos);
    EXPECT_NE(negative.warnings[0].find("clamped to 0"), std::string::npos);
}

TEST(TolerantRules, GlassWithoutAnIndexGetsOrdinaryGlass) {
    const std::string text = WithLine(kMinimalScene, 6, "REFR 1");  // REFRIOR 0 on line 7
    const Scene s = Parse(text);
    EXPECT_EQ(s.materials[0].ior, 1.5f);
    ExpectWarnings(s, {"t.txt:7:9: warning: REFRIOR must be > 0 in MATERIAL 0 because its REFR "
                       "is > 0; read as 1.5 (ordinary glass) (an error with --strict)"});
    EXPECT_TRUE(FailsAt(text, "7:9", "REFRIOR must be > 0 in MATERIAL 0", kStrict));
}

TEST(TolerantRules, CommasBetweenValuesAreSeparators) {
    const std::string text = WithLine(kMinimalScene, 2, "RGB 0.75, 0.5,0.25");  // pr3
    const Scene s = Parse(text);
    EXPECT_EQ(s.materials[0].rgb, glm::vec3(0.75f, 0.5f, 0.25f));
    ExpectWarnings(s, {"t.txt:2:5: warning: malformed number '0.75,' for RGB (expected 3 "
                       "numbers); commas read as separators (an error with --strict)"});
    EXPECT_TRUE(FailsAt(text, "2:5", "malformed number '0.75,' for RGB", kStrict));
    // Several lines with commas: one warning, then a note counting the repeats.
    const Scene twice = Parse(WithLine(text, 4, "SPECRGB 1, 1, 1"));
    EXPECT_EQ(twice.materials[0].specRgb, glm::vec3(1.0f));
    EXPECT_EQ(twice.repeatedWarnings, 1);
}

TEST(TolerantRules, ADoubledDecimalPointIsReadAsAtofReadIt) {
    const std::string text = WithLine(kMinimalScene, 27, "TRANS 2 1.5.5 -3");  // pr15
    const Scene s = Parse(text);
    EXPECT_EQ(s.objects[0].frames[0].translate, glm::vec3(2.0f, 1.5f, -3.0f));
    ExpectWarnings(s, {"t.txt:27:9: warning: malformed number '1.5.5' for TRANS (expected 3 "
                       "numbers); read as 1.5, what atof (the base code's reader) made of it (an "
                       "error with --strict)"});
    EXPECT_TRUE(FailsAt(text, "27:9", "malformed number '1.5.5' for TRANS", kStrict));
    EXPECT_EQ(
        Parse(WithLine(kMinimalScene, 27, "TRANS -12.25.5 0 0")).objects[0].frames[0].translate.x,
        -12.25f);
    // No single reading: errors in both modes.
    for (const char* bad : {"1..5", "1.5.5.5", ".5.5", "1.5e2.5", "1.5."})
        EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 27, std::string("TRANS 1 ") + bad + " 3"),
                            "27:9", std::string("malformed number '") + bad + "'"))
            << bad;
}

TEST(TolerantRules, MissingMaterialIdsUseTheNearest) {
    const std::string text = WithLine(kMinimalScene, 25, "material -1");  // pr6
    const Scene s = Parse(text);
    EXPECT_EQ(s.objects[0].material, 0);
    ExpectWarnings(s, {"t.txt:25:10: warning: material -1 does not exist (the scene defines 1 "
                       "material, ids 0 to 0); used material 0, the nearest id (an error with "
                       "--strict)"});
    EXPECT_TRUE(FailsAt(text, "25:10", "material -1 does not exist", kStrict));
    EXPECT_EQ(Parse(WithLine(kMinimalScene, 25, "material 7")).objects[0].material, 0);
}

TEST(TolerantRules, MissingMaterialKeysReadAsZero) {
    const std::string text = WithLine(kMinimalScene, 3, "");  // no SPECEX
    const Scene s = Parse(text);
    EXPECT_EQ(s.materials[0].specExponent, 0.0f);
    ExpectWarnings(s, {"t.txt:1:1: warning: MATERIAL 0 is missing SPECEX; read as 0 (an error "
                       "with --strict)"});
    EXPECT_TRUE(FailsAt(text, "1:1", "MATERIAL 0 is missing SPECEX", kStrict));
}

TEST(TolerantRules, NegativeColoursAreClampedToZero) {
    const Scene s = Parse(WithLine(kMinimalScene, 2, "RGB 1 -0.1 1"));
    EXPECT_EQ(s.materials[0].rgb, glm::vec3(1.0f, 0.0f, 1.0f));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0].rfind("t.txt:2:7: warning: negative RGB value '-0.1'", 0), 0u);
}

TEST(TolerantRules, AnUnusedMaterialNeverStopsAFile) {
    // MATERIAL 1 (no object uses it) has a value nothing can read.
    const std::string bad = kMinimalScene +
                            "MATERIAL 1\nRGB abc 1 1\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\n"
                            "REFRIOR 0\nSCATTER 0\nABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 0\n";
    const Scene s = Parse(bad);
    EXPECT_EQ(s.materials.size(), 2u);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0],
              "t.txt:30:1: warning: MATERIAL 1 cannot be read, but no object uses it; ignored "
              "(t.txt:31:5: error: malformed number 'abc' for RGB (expected 3 numbers))");
    // Used, it is the error it always was, with a note naming the object.
    try {
        Parse(WithLine(bad, 25, "material 1"));
        ADD_FAILURE() << "an object uses the unreadable material";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "t.txt:31:5: error: malformed number 'abc' for RGB (expected 3 numbers)\n"
                  "t.txt:23:1: note: the material of OBJECT 0");
    }
    EXPECT_TRUE(FailsAt(bad, "31:5", "malformed number 'abc'", kStrict));
}

TEST(TolerantRules, AnIdOutOfOrderSkipsItsBlockAsTheBaseDid) {
    // One fork defines MATERIAL 9 twice; the base printed an error and skipped the second.
    const std::string text = kMinimalScene +
                             "MATERIAL 0\nRGB 0 0 0\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\n"
                             "REFRIOR 0\nSCATTER 0\nABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 9\n";
    const Scene s = Parse(text);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].emittance, 0.0f);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0],
              "t.txt:30:10: warning: MATERIAL 0 out of order (expected MATERIAL 1; ids count 0, "
              "1, 2, ... in file order); block ignored, as the base code did (an error with "
              "--strict)");
    EXPECT_TRUE(FailsAt(text, "30:10", "MATERIAL 0 out of order", kStrict));
}

TEST(TolerantRules, UnknownKeysWarnAndStrictStops) {
    const std::string text = WithLine(kMinimalScene, 8, "SCATTER 0\nROUGHNESS 0.2");
    const Scene s = Parse(text);
    ExpectWarnings(s, {"t.txt:9:1: warning: unknown key 'ROUGHNESS' in MATERIAL 0; ignored"});
    EXPECT_TRUE(FailsAt(text, "9:1", "unknown key 'ROUGHNESS'", kStrict));
}

}  // namespace
}  // namespace aperture

namespace aperture {
namespace {

TEST(TolerantRules, ACapitalMaterialLineInAnObjectIsItsMaterial) {
    // A 2017 fork wrote `MATERIAL 4` for an object's material line; followed by TRANS it is
    // no block header.
    const std::string text = testing_util::WithLine(testing_util::kMinimalScene, 25, "MATERIAL 0");
    const Scene s = testing_util::Parse(text);
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].material, 0);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0],
              "t.txt:25:1: warning: 'MATERIAL' in OBJECT 0 (an object's material line is "
              "'material'); read as its material line (an error with --strict)");
}

}  // namespace
}  // namespace aperture
