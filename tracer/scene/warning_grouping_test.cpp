// Repeated warnings are grouped: scenes written for other forks repeat the same ignored key in
// every block, and dozens of identical lines hid the one warning that mattered. Each kind is
// shown once at its first position, a note per repeated kind counts the rest, and a last note
// gives the total not shown.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tracer/scene/parser.h"
#include "tracer/scene/scene_test_util.h"

namespace aperture {
namespace {

using testing_util::kMinimalScene;
using testing_util::Parse;

// kMinimalScene with its material repeated `count` times (ids 0..count-1), each holding an
// unknown `MAPID` key on its second line and a fork's `DIFFCOE` on its third.
std::string SceneWithForkKeysInMaterials(int count) {
    const std::string material =
        "RGB 1 1 1\nMAPID 3\nDIFFCOE 0.5\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\n"
        "SCATTER 0\nABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 0\n";
    std::string text;
    for (int id = 0; id < count; ++id)
        text += "MATERIAL " + std::to_string(id) + "\n" + material;
    return text + kMinimalScene.substr(kMinimalScene.find("CAMERA"));
}

TEST(WarningGrouping, EachKindIsShownOnceThenCounted) {
    // 13 lines a material: MAPID on lines 3, 16, 29, 42; DIFFCOE on 4, 17, 30, 43.
    const Scene s = Parse(SceneWithForkKeysInMaterials(4));
    const std::vector<std::string> expected = {
        "t.txt:3:1: warning: unknown key 'MAPID' in MATERIAL 0; ignored",
        "t.txt:4:1: warning: 'DIFFCOE' in MATERIAL 0 (a fork's extension) is not supported and "
        "ignored",
        "t.txt:3:1: note: 'MAPID' in MATERIAL blocks ignored 4 times, first here; 3 repeats not "
        "shown (last at line 42)",
        "t.txt:4:1: note: 'DIFFCOE' in MATERIAL blocks ignored 4 times, first here; 3 repeats not "
        "shown (last at line 43)",
        "t.txt: note: 6 repeated warnings not shown (each kind is listed once above; --strict "
        "stops at the first)",
    };
    EXPECT_EQ(s.warnings, expected);
    EXPECT_EQ(s.repeatedWarnings, 6);
}

TEST(WarningGrouping, ASingleWarningHasNoNote) {
    const Scene s = Parse(SceneWithForkKeysInMaterials(1));
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_EQ(s.repeatedWarnings, 0);
    for (const std::string& w : s.warnings)
        EXPECT_EQ(w.find("note"), std::string::npos) << w;
}

TEST(WarningGrouping, WarningsOfOneKeyInDifferentBlockTypesAreDifferentKinds) {
    // MAPID once in the material and once in the camera frame: two kinds, nothing hidden.
    std::string text = SceneWithForkKeysInMaterials(1);
    text.insert(text.find("EYE"), "MAPID 1\n");
    const Scene s = Parse(text);
    EXPECT_EQ(s.repeatedWarnings, 0);
    EXPECT_EQ(s.warnings.size(), 3u);
}

TEST(WarningGrouping, StrictModeStillStopsAtTheFirst) {
    try {
        Parse(SceneWithForkKeysInMaterials(4), {.strict = true});
        FAIL() << "strict mode accepted an unknown key";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "t.txt:3:1: error: unknown key 'MAPID' in MATERIAL 0; ignored");
    }
}

// The 2013 scene of the corpus with MAP lines: 30 warnings, of which 24 are the same three
// fork keys (MBV, MAP, BUMP) in each of its 9 objects.
TEST(WarningGrouping, Upstream2013SceneWithMapLines) {
    const std::string path = APERTURE_SOURCE_DIR "/scenes/upstream/pr3-FinalScene3.txt";
    const Scene s = LoadScene(path);
    ASSERT_EQ(s.warnings.size(), 10u);  // 6 warnings, 3 notes, 1 total
    EXPECT_EQ(s.repeatedWarnings, 24);
    EXPECT_EQ(s.warnings[4],
              path +
                  ":141:1: warning: 'MAP' in frame 0 of OBJECT 0 (a fork's extension) is not "
                  "supported and ignored");
    EXPECT_EQ(s.warnings[7],
              path +
                  ":141:1: note: 'MAP' in OBJECT frames ignored 9 times, first here; 8 repeats "
                  "not shown (last at line 230)");
    EXPECT_EQ(s.warnings[9], path +
                                 ": note: 24 repeated warnings not shown (each kind is listed "
                                 "once above; --strict stops at the first)");
}

}  // namespace
}  // namespace aperture
