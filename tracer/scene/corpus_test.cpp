// The 40 real scene files of scenes/upstream/: each loads (with an exact warning
// count) or fails at an exact line:col: 33 load, the empty pr25-error fails, and so do the
// six whose OBJ files were never committed. Every outcome below was read and checked against the
// format rules (docs/guide/scene-format.md), not just recorded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tracer/scene/parser.h"
#include "tracer/scene/scene_checks.h"

namespace aperture {
namespace {

const std::string kCorpusDir = APERTURE_SOURCE_DIR "/scenes/upstream";

struct Outcome {
    int warnings = -1;    // loads with this many warnings; -1: fails
    std::string lineCol;  // where it fails
    std::string phrase;   // part of the error message
};

Outcome Loads(int warnings) {
    return {warnings, "", ""};
}
Outcome Fails(std::string lineCol, std::string phrase) {
    return {-1, std::move(lineCol), std::move(phrase)};
}

// REFL 1 + REFR 1 is how many forks wrote "glass" (the README called both flags); the pinned
// semantics make them probabilities of one choice, so a sum above 1 is scaled to 1 with one
// warning (column 13: the later of the two values). Rows marked "+1 REFL+REFR" count it.
// In the default tolerant mode every file whose meshes exist loads; what the format does not
// allow is repaired with a warning, and strict mode stops at the first of them.

const std::map<std::string, Outcome>& ExpectedOutcomes() {
    static const std::map<std::string, Outcome> table = {
        {"base-sampleScene.txt", Loads(0)},
        // A `TEXTURE NULL` / `TEXTURE texture.bmp` key in each of its 10 materials.
        {"pr10-sampleScene.txt", Loads(10)},
        {"pr11-sampleScene.txt", Loads(1)},   // +1 REFL+REFR: MATERIAL 5 "glass"
        {"pr11-sampleScene2.txt", Loads(1)},  // +1 REFL+REFR: same material
        {"pr12-sampleScene.txt", Loads(0)},
        // DIFFCOE in each of 9 materials, FOCALLEN and APER; +1 REFL+REFR (MATERIAL 4).
        {"pr13-sampleScene2.txt", Loads(12)},
        // DIFFCOE in each of 10 materials, FOCALLEN, APER; +2 REFL+REFR (MATERIALs 4 and 5).
        {"pr13-sampleSceneDOF.txt", Loads(14)},
        // "C:\Users\Zhen Gou\...\data\mineMine.obj": the whole line is the path (it has spaces);
        // the OBJ was never committed, and no folder near the scene has it.
        {"pr13-sampleSceneObj.txt",
         Fails("184:1",
               "OBJ file 'C:\\Users\\Zhen Gou\\Documents\\Visual Studio 2010\\Projects\\"
               "Project3-Pathtracer\\data\\mineMine.obj' not found")},
        {"pr13-sampleSceneObj2.txt", Fails("171:1", "data\\diamondMZH.obj' not found")},
        {"pr13-sampleSceneSSS.txt", Loads(12)},  // as pr13-sampleScene2
        // APERTURE and FOCALLENGTH in the camera: other forks' DOF spellings.
        {"pr14-sampleScene.txt", Loads(2)},
        // The format author's DOF scene, with its typo `TRANS 2 1.5.5 -3`: read as 1.5, as
        // atof did (its author's renders used that), with a warning.
        {"pr15-sampleScene.txt", Loads(1)},
        {"pr16-sampleScene.txt", Loads(0)},  // comments after values and commented-out blocks
        {"pr17-sampleScene.txt", Loads(0)},
        {"pr17-sampleScene_-_Copy.txt", Loads(0)},
        // Three top-level TEXTURE blocks and a `texture N` line in each of its 9 objects.
        {"pr18-sampleScene_02.txt", Loads(12)},
        // TEXTURE in each of 9 materials, FOCL and APTR; +1 REFL+REFR (MATERIAL 5 "glass").
        {"pr19-sampleScene.txt", Loads(12)},
        {"pr19-sampleScene2.txt", Fails("179:1", "OBJ file 'diamond.obj' not found")},
        {"pr20-sampleScene.txt", Loads(1)},  // DEPTH -10 (a fork's path depth), in frame 0
        {"pr20-scene1.txt", Loads(1)},       // DEPTH -7.5
        {"pr20-scene2.txt", Loads(0)},
        {"pr20-simpleScene.txt", Loads(0)},
        {"pr21-sampleScene.txt", Loads(0)},   // CRLF line endings
        {"pr23-sampleScene2.txt", Loads(2)},  // FOCAL and APERTURE
        {"pr24-sampleScene2.txt", Loads(0)},
        {"pr25-error.txt", Fails("1:1", "empty scene file")},  // zero bytes
        {"pr25-sampleScene.txt", Loads(0)},
        // `RGB 0.75, 0.5, 0.5` (commas read as separators) in 14 materials and keys; +1
        // REFL+REFR; DOFL, DOFR; MBV, MAP and BUMP in each of its 14 objects.
        {"pr3-CompareScene.txt", Loads(46)},
        {"pr3-FinalScene.txt", Fails("189:1", "OBJ file 'obj/tetra.obj' not found")},
        // DOFL and DOFR in frame 0, then MBV, MAP and BUMP in each of its 9 objects.
        {"pr3-FinalScene2.txt", Loads(29)},
        {"pr3-FinalScene3.txt", Loads(30)},  // as pr3-FinalScene2, +1 REFL+REFR
        // MATERIAL 7: REFR 1 with REFRIOR 0, read as 1.5; FOCAL, APERTURE; +2 REFL+REFR.
        {"pr6-myScene.txt", Loads(5)},
        {"pr6-myScene0.txt", Loads(3)},  // FOCAL, APERTURE, +1 REFL+REFR
        {"pr6-myScene1.txt", Loads(3)},  // likewise
        // `material -1` to `-4` in six objects (their author's texture ids?), each used
        // material 0; FOCAL, APERTURE; +2 REFL+REFR.
        {"pr6-myScene1Texture.txt", Loads(10)},
        // As pr6-myScene, but OBJECT 5 is a Windows path to hexGem.obj, never committed.
        {"pr6-myScene2.txt", Fails("187:1", "data\\scenes\\hexGem.obj' not found")},
        {"pr6-myScene3.txt", Fails("187:1", "data\\scenes\\crystal1.obj' not found")},
        // As pr6-myScene, plus `material -1` in OBJECT 8.
        {"pr6-mySceneTexture.txt", Loads(6)},
        {"pr6-sampleScene.txt", Loads(2)},  // FOCAL and APERTURE
        // DOF_DIST, DOF_APER, `SPECEX 0 0 0` (extra tokens), +1 REFL+REFR; its DEPTH 16 is
        // read as the path depth.
        {"pr8-sampleScene.txt", Loads(4)},
    };
    return table;
}

std::vector<std::string> ListCorpus() {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(kCorpusDir, ec))
        if (entry.path().extension() == ".txt")
            names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// A silently missing or changed corpus must fail, not shrink the parametrized test to nothing.
TEST(Corpus, EveryFileWhoseMeshesExistLoads) {
    int loads = 0;
    for (const auto& [name, outcome] : ExpectedOutcomes())
        loads += outcome.warnings >= 0;
    EXPECT_EQ(loads, 33);
}

TEST(Corpus, HasTheFortyFilesOfTheTable) {
    const std::vector<std::string> names = ListCorpus();
    EXPECT_EQ(names.size(), 40u) << "corpus folder: " << kCorpusDir;
    for (const std::string& name : names)
        EXPECT_TRUE(ExpectedOutcomes().count(name)) << name << " has no row in the table";
    for (const auto& [name, outcome] : ExpectedOutcomes())
        EXPECT_TRUE(std::find(names.begin(), names.end(), name) != names.end())
            << name << " is missing from " << kCorpusDir;
}

class CorpusFile : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusFile, HasItsExpectedOutcome) {
    const std::string path = kCorpusDir + "/" + GetParam();
    const auto row = ExpectedOutcomes().find(GetParam());
    ASSERT_NE(row, ExpectedOutcomes().end()) << GetParam();
    const Outcome& expected = row->second;
    if (expected.warnings < 0) {
        try {
            LoadScene(path);
            FAIL() << "loaded; expected an error at " << expected.lineCol;
        } catch (const SceneError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind(path + ":" + expected.lineCol + ": error: ", 0), 0u) << what;
            EXPECT_NE(what.find(expected.phrase), std::string::npos) << what;
        }
        return;
    }
    const Scene scene = LoadScene(path);
    // The table counts every warning; repeats of a kind are shown once, plus notes.
    int shown = 0, notes = 0;
    for (const std::string& w : scene.warnings) {
        EXPECT_EQ(w.rfind(path + ":", 0), 0u) << w;
        if (w.find(": warning: ") != std::string::npos)
            ++shown;
        if (w.find(": note: ") != std::string::npos)
            ++notes;
    }
    EXPECT_EQ(shown + notes, int(scene.warnings.size()));
    EXPECT_EQ(shown + scene.repeatedWarnings, expected.warnings);
    EXPECT_EQ(notes > 0, scene.repeatedWarnings > 0);
    EXPECT_FALSE(scene.materials.empty());
    EXPECT_FALSE(scene.objects.empty());
    // All of them are Cornell-box variants viewed from outside the box's contents.
    EXPECT_TRUE(EyeInsideObjectWarnings(scene, 0).empty());
    // Strict mode: clean files still load; the others fail at their first warning, whose
    // problem (the warning without what tolerant mode did about it) is the error.
    if (scene.warnings.empty()) {
        EXPECT_NO_THROW(LoadScene(path, {.strict = true}));
    } else {
        std::string first = scene.warnings.front();
        first.replace(first.find(": warning: "), 11, ": error: ");
        try {
            LoadScene(path, {.strict = true});
            ADD_FAILURE() << "strict mode loaded a file with warnings";
        } catch (const SceneError& e) {
            const std::string what = e.what();
            EXPECT_EQ(first.rfind(what, 0), 0u) << what << "\nis not the start of\n" << first;
            EXPECT_GT(what.size(), path.size() + 20) << what;
        }
    }
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Upstream, CorpusFile, ::testing::ValuesIn(ListCorpus()), TestName);

}  // namespace
}  // namespace aperture
