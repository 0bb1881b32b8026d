// Edition detection (edition.h): the evidence each edition is recognised by, the note that
// names it, and --edition overriding it.
#include <gtest/gtest.h>

#include "tracer/scene/edition.h"
#include "tracer/scene/parser.h"
#include "tracer/scene/scene_test_util.h"

namespace aperture {
namespace {

using testing_util::kMinimalScene;

// A 2015-2023 scene: 7-line material, 5 counted camera lines, no frames.
std::string LaterEditionScene(const std::string& aim) {
    return "MATERIAL 0\nRGB 1 1 1\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\n"
           "EMITTANCE 0\n\nCAMERA\nRES 80 60\nFOVY 45\nITERATIONS 5\nDEPTH 8\nFILE cornell\n"
           "EYE 0 5 10.5\n" +
           aim +
           "\nUP 0 1 0\n\nOBJECT 0\ncube\nmaterial 0\nTRANS 0 1 0\nROTAT 0 0 0\n"
           "SCALE 2 2 2\n";
}

TEST(EditionDetect, EachEditionByItsOwnKeys) {
    EXPECT_EQ(DetectEdition(kMinimalScene, "a.txt").edition, Edition::Cis2014);
    EXPECT_EQ(DetectEdition(kMinimalScene, "a.txt").reason,
              "10-line materials and frame keyframes: the 2013-2014 edition");
    const EditionGuess e2015 = DetectEdition(LaterEditionScene("VIEW 0 0 -1"), "a.txt");
    EXPECT_EQ(e2015.edition, Edition::Cis2015);
    EXPECT_EQ(e2015.reason,
              "7-line materials, DEPTH and VIEW without frame lines: the 2015 edition");
    const EditionGuess e2016 = DetectEdition(LaterEditionScene("LOOKAT 0 5 0"), "a.txt");
    EXPECT_EQ(e2016.edition, Edition::Cis2016);
    EXPECT_EQ(e2016.reason, "7-line materials and LOOKAT: the 2016-2023 edition");
    EXPECT_EQ(DetectEdition("{}", "scene.JSON").edition, Edition::Json);
    EXPECT_EQ(DetectEdition("\xEF\xBB\xBF \n {\"Camera\": {}}", "scene.txt").reason,
              "text starting with '{': the JSON edition (2024 on)");
    // A comment that mentions a key is not the key.
    EXPECT_EQ(DetectEdition("// LOOKAT would be 2016\n" + kMinimalScene, "a.txt").edition,
              Edition::Cis2014);
}

TEST(EditionDetect, EditionNames) {
    EXPECT_EQ(ParseEditionName("2013"), Edition::Cis2014);
    EXPECT_EQ(ParseEditionName("2015"), Edition::Cis2015);
    EXPECT_EQ(ParseEditionName("2019"), Edition::Cis2016);
    EXPECT_EQ(ParseEditionName("2016-2023"), Edition::Cis2016);
    EXPECT_EQ(ParseEditionName("2025"), Edition::Json);
    EXPECT_EQ(ParseEditionName("2012"), std::nullopt);
    EXPECT_EQ(ParseEditionName("yaml"), std::nullopt);
}

TEST(EditionDetect, TheNoteNamesTheEditionAndForcingOneSaysSo) {
    const Scene s = ParseSceneText(LaterEditionScene("LOOKAT 0 5 0"), "a.txt", "");
    ASSERT_FALSE(s.notes.empty());
    EXPECT_EQ(s.notes[0], "a.txt: note: 7-line materials and LOOKAT: the 2016-2023 edition");
    // Read as 2014, the 7-line materials miss three keys (read as 0) and the camera has no
    // frames (an error: 2014 requires them).
    const std::string later = LaterEditionScene("VIEW 0 0 -1");
    try {
        ParseSceneText(later, "a.txt", "", {.edition = Edition::Cis2014});
        ADD_FAILURE() << "a frame-less camera read as 2014";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("a.txt:16:1: error: EYE before the first frame", 0),
                  0u)
            << e.what();
    }
    const Scene forced = ParseSceneText(later, "a.txt", "", {.edition = Edition::Cis2016});
    EXPECT_EQ(forced.notes[0],
              "a.txt: note: --edition 2016: read as the 2016-2023 edition (detection alone: "
              "7-line materials, DEPTH and VIEW without frame lines: the 2015 edition)");
}

TEST(EditionDetect, LaterTextEditionsMapOntoTheModel) {
    const Scene s = ParseSceneText(LaterEditionScene("LOOKAT 0 5 0"), "a.txt", "");
    EXPECT_TRUE(s.warnings.empty());
    ASSERT_EQ(s.camera.frames.size(), 1u);
    EXPECT_EQ(s.camera.frames[0].view, glm::vec3(0.0f, 0.0f, -1.0f));  // normalize(LOOKAT - EYE)
    EXPECT_EQ(s.camera.maxDepth, 8);
    EXPECT_EQ(s.materials[0].scatter, 0.0f);
    ASSERT_EQ(s.objects[0].frames.size(), 1u);
    EXPECT_EQ(s.objects[0].frames[0].translate, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(s.objects[0].frames[0].scale, glm::vec3(2.0f));
    // LOOKAT off the axis: a unit direction toward the point.
    const Scene tilted = ParseSceneText(LaterEditionScene("LOOKAT 3 5 6.5"), "a.txt", "");
    EXPECT_EQ(tilted.camera.frames[0].view, glm::vec3(0.6f, 0.0f, -0.8f));
    // VIEW stays a direction whose length places the image plane, as in 2014.
    const Scene view = ParseSceneText(LaterEditionScene("VIEW 0 0 -2"), "a.txt", "");
    EXPECT_EQ(view.camera.frames[0].view, glm::vec3(0.0f, 0.0f, -2.0f));
}

TEST(EditionDetect, DepthIsBouncesPerPathOrIgnored) {
    // DEPTH N is N bounces, which is Aperture's --max-depth N (docs/scene-editions.md).
    const std::string later = LaterEditionScene("VIEW 0 0 -1");
    EXPECT_EQ(ParseSceneText(later, "a.txt", "").camera.maxDepth, 8);
    const std::string bad = testing_util::WithLine(later, 14, "DEPTH -10");
    const Scene s = ParseSceneText(bad, "a.txt", "");
    EXPECT_EQ(s.camera.maxDepth, 0);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0],
              "a.txt:14:7: warning: DEPTH '-10' is not a path depth (expected an integer from 1 "
              "to 64); ignored (--max-depth decides) (an error with --strict)");
    // A 2014 file without DEPTH leaves it to --max-depth.
    EXPECT_EQ(testing_util::Parse(kMinimalScene).camera.maxDepth, 0);
}

}  // namespace
}  // namespace aperture

namespace aperture {
namespace {

TEST(EditionDetect, LaterForksDepthOfFieldSpellingsAreReadWithANote) {
    const std::string text = testing_util::WithLine(LaterEditionScene("LOOKAT 0 5 0"), 14,
                                                    "DEPTH 8\nFOCALDIST 10.5\nLENSRADIUS 0.25");
    const Scene s = ParseSceneText(text, "a.txt", "");
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_EQ(s.camera.frames[0].dof, 10.5f);
    // Lens radius 0.25 world units = 0.5 * APERATURE * |VIEW| * tan(45 deg) / 60.
    EXPECT_FLOAT_EQ(s.camera.frames[0].aperture, 2.0f * 0.25f * 60.0f);
    ASSERT_EQ(s.notes.size(), 3u);
    EXPECT_EQ(s.notes[1],
              "a.txt:15:1: note: read 'FOCALDIST' as the focus distance (Aperture's DOF)");
}

}  // namespace
}  // namespace aperture
