// Every error of the parser, each at its exact line:col, on one-line edits of the minimal
// scene in scene_test_util.h (whose line numbers and value columns the expectations cite).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tracer/scene/parser.h"
#include "tracer/scene/scene_test_util.h"

namespace aperture {
namespace {

using testing_util::FailsAt;
using testing_util::kMinimalScene;
using testing_util::Parse;
using testing_util::WithLine;

// The rules that tolerant mode (the default) repairs with a warning are errors in strict
// mode, with the same text and position as before tolerant mode existed.
::testing::AssertionResult StrictFailsAt(const std::string& text, const std::string& lineCol,
                                         const std::string& phrase) {
    return FailsAt(text, lineCol, phrase, {.strict = true});
}

std::string Blank(std::string text, std::initializer_list<int> lines) {
    for (int line : lines)
        text = WithLine(text, line, "");
    return text;
}

TEST(ParserErrors, MalformedNumbers) {
    EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 27, "TRANS 2 1.5.5 -3"), "27:9",
                              "malformed number '1.5.5' for TRANS (expected 3 numbers)"));
    for (const char* bad : {"nan", "inf", "1e", "abc", "1,5", "0x1"})
        EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 27, std::string("TRANS 1 ") + bad + " 3"),
                                  "27:9", std::string("malformed number '") + bad + "'"))
            << bad;
    EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 5, "REFL abc"), "5:6",
                              "malformed number 'abc' for REFL (expected 1 number)"));
    EXPECT_TRUE(
        StrictFailsAt(WithLine(kMinimalScene, 19, "EYE 0 4.5 1e999"), "19:11", "malformed"));
}

TEST(ParserErrors, MissingValues) {
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 27, "TRANS 1 2"), "27:1",
                        "missing value for TRANS (expected 3 numbers, found 2)"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 2, "RGB"), "2:1", "missing value for RGB"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 11, "EMITTANCE // none"), "11:1",
                        "missing value for EMITTANCE (expected 1 number, found 0)"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 14, "RES 800"), "14:1",
                        "missing value for RES (expected 2 integers)"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 17, "FILE"), "17:1", "missing value for FILE"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 25, "material"), "25:1",
                        "missing value for material (expected a material id)"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 26, "frame"), "26:1", "missing value for frame"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 1, "MATERIAL"), "1:1", "missing id for MATERIAL"));
}

TEST(ParserErrors, MissingRequiredKeysPointAtTheHeader) {
    const char* materialKeys[] = {"RGB",     "SPECEX",  "SPECRGB",  "REFL",      "REFR",
                                  "REFRIOR", "SCATTER", "ABSCOEFF", "RSCTCOEFF", "EMITTANCE"};
    for (int k = 0; k < 10; ++k)
        EXPECT_TRUE(StrictFailsAt(Blank(kMinimalScene, {2 + k}), "1:1",
                                  std::string("MATERIAL 0 is missing ") + materialKeys[k]))
            << materialKeys[k];
    const char* cameraKeys[] = {"RES", "FOVY", "ITERATIONS", "FILE"};
    for (int k = 0; k < 4; ++k)
        EXPECT_TRUE(StrictFailsAt(Blank(kMinimalScene, {14 + k}), "13:1",
                                  std::string("CAMERA is missing ") + cameraKeys[k]));
    const char* frameKeys[] = {"EYE", "VIEW", "UP"};
    for (int k = 0; k < 3; ++k)
        EXPECT_TRUE(StrictFailsAt(Blank(kMinimalScene, {19 + k}), "18:1",
                                  std::string("frame 0 of CAMERA is missing ") + frameKeys[k]));
    const char* objectKeys[] = {"TRANS", "ROTAT", "SCALE"};
    for (int k = 0; k < 3; ++k)
        EXPECT_TRUE(StrictFailsAt(Blank(kMinimalScene, {27 + k}), "26:1",
                                  std::string("frame 0 of OBJECT 0 is missing ") + objectKeys[k]));
    EXPECT_TRUE(StrictFailsAt(Blank(kMinimalScene, {25}), "23:1", "OBJECT 0 is missing material"));
    EXPECT_TRUE(
        StrictFailsAt(Blank(kMinimalScene, {24}), "23:1", "OBJECT 0 is missing its type line"));
    EXPECT_TRUE(
        StrictFailsAt(Blank(kMinimalScene, {18, 19, 20, 21}), "13:1", "CAMERA has no frames"));
    EXPECT_TRUE(
        StrictFailsAt(Blank(kMinimalScene, {26, 27, 28, 29}), "23:1", "OBJECT 0 has no frames"));
    // Frame keys before the first frame line.
    EXPECT_TRUE(StrictFailsAt(Blank(kMinimalScene, {18}), "19:1", "EYE before the first frame"));
    EXPECT_TRUE(StrictFailsAt(Blank(kMinimalScene, {26}), "27:1", "TRANS before the first frame"));
}

// A misspelt key is reported at its own line and column with the nearest key, and the key it
// leaves missing is reported there too, not at the block's header.
TEST(ParserErrors, AMisspeltKeyIsReportedWhereItIsWritten) {
    const std::string text = WithLine(kMinimalScene, 11, "EMITANCE 0");
    const Scene s = Parse(text);
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_NE(s.warnings[0].find(":11:1: warning: unknown key 'EMITANCE' in MATERIAL 0 (did you "
                                 "mean EMITTANCE?); ignored"),
              std::string::npos)
        << s.warnings[0];
    EXPECT_NE(s.warnings[1].find(":11:1: warning: MATERIAL 0 is missing EMITTANCE: 'EMITANCE' "
                                 "here looks like it misspelt; read as 0"),
              std::string::npos)
        << s.warnings[1];
    EXPECT_TRUE(StrictFailsAt(text, "11:1", "(did you mean EMITTANCE?)"));
}

TEST(ParserErrors, DuplicateKeys) {
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 2, "RGB 1 1 1\nRGB 0 0 0"), "3:1",
                        "duplicate RGB in MATERIAL 0 (RGB already given at line 2)"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 15, "FOVY 25\nFOVY 30"), "16:1",
                        "duplicate FOVY in CAMERA"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 21, "UP 0 1 0\n  EYE 0 0 0"), "22:3",
                        "duplicate EYE in frame 0 of CAMERA"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 25, "material 0\nmaterial 0"), "26:1",
                        "duplicate material in OBJECT 0"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 27, "TRANS 1 2 3\nTRANS 1 2 3"), "28:1",
                        "duplicate TRANS in frame 0 of OBJECT 0"));
}

TEST(ParserErrors, IdsOutOfOrder) {
    EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 1, "MATERIAL 1"), "1:10",
                              "MATERIAL 1 out of order (expected MATERIAL 0"));
    EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 1, "MATERIAL x"), "1:10",
                              "malformed material id 'x'"));
    EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 23, "OBJECT 1"), "23:8",
                              "OBJECT 1 out of order (expected OBJECT 0"));
    EXPECT_TRUE(StrictFailsAt(kMinimalScene + "OBJECT 2\ncube\n", "30:8", "expected OBJECT 1"));
    EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 18, "frame 1"), "18:7",
                              "frame 1 out of order in CAMERA (expected frame 0)"));
    EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 26, "frame 1"), "26:7",
                              "frame 1 out of order in OBJECT 0 (expected frame 0)"));
    EXPECT_TRUE(StrictFailsAt(kMinimalScene + "frame 2\n", "30:7", "expected frame 1"));
}

TEST(ParserErrors, MaterialMustExist) {
    EXPECT_TRUE(
        StrictFailsAt(WithLine(kMinimalScene, 25, "material 3"), "25:10",
                      "material 3 does not exist (the scene defines 1 material, ids 0 to 0)"));
    EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 25, "material -1"), "25:10",
                              "material -1 does not exist"));
    EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 25, "material 0.5"), "25:10",
                              "malformed integer '0.5' for material"));
}

TEST(ParserErrors, UnknownObjectType) {
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 24, "box"), "24:1",
                        "unknown object type 'box' (expected cube, sphere or a path ending in "
                        ".obj, .gltf or .glb)"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 24, "  Cube"), "24:3", "unknown object type"));
}

TEST(ParserErrors, MissingObjFile) {
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 24, "obj/tetra.obj"), "24:1",
                        "OBJ file 'obj/tetra.obj' not found"));
}

TEST(ParserErrors, CameraValues) {
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 14, "RES 0 600"), "14:5", "non-positive RES"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 14, "RES 800 -1"), "14:9", "non-positive RES"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 14, "RES 800.5 600"), "14:5",
                        "malformed integer '800.5' for RES (expected 2 integers)"));
    EXPECT_TRUE(
        FailsAt(WithLine(kMinimalScene, 16, "ITERATIONS 0"), "16:12", "non-positive ITERATIONS"));
    EXPECT_TRUE(
        FailsAt(WithLine(kMinimalScene, 16, "ITERATIONS 10.5"), "16:12", "malformed integer"));
    for (const char* fovy : {"0", "90", "95", "-5"})
        EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 15, std::string("FOVY ") + fovy), "15:6",
                            "out of range (expected a vertical half-angle in degrees"))
            << fovy;
    EXPECT_NO_THROW(Parse(WithLine(kMinimalScene, 15, "FOVY 89.9")));
    EXPECT_NO_THROW(Parse(WithLine(kMinimalScene, 15, "FOVY 0.1")));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 20, "VIEW 0 0 0"), "20:1", "zero-length VIEW"));
    EXPECT_TRUE(
        FailsAt(WithLine(kMinimalScene, 21, "UP 0 0 -2"), "21:1", "UP is parallel to VIEW"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 21, "UP 0 0 0"), "21:1", "zero-length UP"));
    // UP before VIEW: checked when the frame ends, still at the UP line.
    EXPECT_TRUE(FailsAt(WithLine(WithLine(kMinimalScene, 20, "UP 0 0 3"), 21, "VIEW 0 0 -1"),
                        "20:1", "UP is parallel to VIEW"));
    EXPECT_NO_THROW(Parse(WithLine(kMinimalScene, 21, "UP 0 1 1")));  // need not be orthogonal
}

TEST(ParserErrors, DofValues) {
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 17, "FILE out.png\nDOF -1"), "18:5",
                        "negative DOF '-1' in CAMERA"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 21, "UP 0 1 0\nAPERATURE -2"), "22:11",
                        "negative APERATURE '-2' in frame 0 of CAMERA"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 21, "UP 0 1 0\nDOF 1\nDOF 2"), "23:1",
                        "duplicate DOF in frame 0 of CAMERA"));
}

TEST(ParserErrors, ZeroScale) {
    EXPECT_TRUE(
        FailsAt(WithLine(kMinimalScene, 29, "SCALE 1 0 3"), "29:9", "SCALE component '0' is zero"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 29, "SCALE -0 2 3"), "29:7", "is zero"));
    EXPECT_NO_THROW(Parse(WithLine(kMinimalScene, 29, "SCALE -1 .001 3")));
}

TEST(ParserErrors, MaterialValues) {
    struct Case {
        int line;
        const char* text;
        const char* lineCol;
        const char* phrase;
    };
    for (const Case& c : {Case{2, "RGB 1 -0.1 1", "2:7", "negative RGB value '-0.1'"},
                          Case{4, "SPECRGB -1 1 1", "4:9", "negative SPECRGB"},
                          Case{9, "ABSCOEFF 0 0 -1", "9:14", "negative ABSCOEFF"},
                          Case{10, "RSCTCOEFF -1", "10:11", "negative RSCTCOEFF"},
                          Case{11, "EMITTANCE -1", "11:11", "negative EMITTANCE"},
                          Case{5, "REFL 1.5", "5:6", "REFL '1.5' out of range in MATERIAL 0"},
                          Case{6, "REFR -0.1", "6:6", "REFR '-0.1' out of range"}})
        EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, c.line, c.text), c.lineCol, c.phrase))
            << c.text;
    // A sum over 1 is scaled to 1 with a warning at whichever of the two comes later; strict
    // mode makes it an error.
    std::string sum = WithLine(WithLine(kMinimalScene, 5, "REFL .6"), 6, "REFR .5");
    const Scene scaled = Parse(WithLine(sum, 7, "REFRIOR 1.5"));
    ASSERT_EQ(scaled.warnings.size(), 1u);
    EXPECT_NE(scaled.warnings[0].find(":6:6: warning: REFL + REFR = 1.1 exceeds 1"),
              std::string::npos)
        << scaled.warnings[0];
    EXPECT_NEAR(scaled.materials[0].refl, 0.6f / 1.1f, 1e-6f);
    EXPECT_NEAR(scaled.materials[0].refl + scaled.materials[0].refr, 1.0f, 1e-6f);
    sum = WithLine(WithLine(kMinimalScene, 5, "REFR .5"), 6, "REFL .6");
    EXPECT_TRUE(StrictFailsAt(WithLine(sum, 7, "REFRIOR 1.5"), "6:6", "exceeds 1"));
    // pr15's .1 + .9 is exactly 1 in decimal and must pass despite float rounding.
    sum = WithLine(WithLine(kMinimalScene, 5, "REFL .1"), 6, "REFR .9");
    EXPECT_NO_THROW(Parse(WithLine(sum, 7, "REFRIOR 1.5")));
    EXPECT_TRUE(StrictFailsAt(WithLine(kMinimalScene, 6, "REFR .5"), "7:9", "REFRIOR must be > 0"));
    EXPECT_TRUE(StrictFailsAt(WithLine(WithLine(kMinimalScene, 6, "REFR 1"), 7, "REFRIOR -1.5"),
                              "7:9", "REFRIOR must be > 0"));
    EXPECT_NO_THROW(Parse(WithLine(kMinimalScene, 7, "REFRIOR -1")));  // unused without REFR
}

TEST(ParserErrors, EmptyAndBinaryFiles) {
    EXPECT_TRUE(FailsAt("", "1:1", "empty scene file"));
    EXPECT_TRUE(FailsAt("  \n// only a comment\r\n\t\n", "1:1", "empty scene file"));
    EXPECT_TRUE(FailsAt("\xEF\xBB\xBF", "1:1", "empty scene file"));
    EXPECT_TRUE(FailsAt(std::string("MATERIAL 0\nRG\0B 1 1 1\n", 22), "2:3",
                        "not a text scene file (NUL byte)"));
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 2, "RGB 1 1 1 // \xFF"), "2:14",
                        "not a text scene file (invalid UTF-8)"));
    for (const char* bad : {"\xC3", "\xC0\x80", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\x80"})
        EXPECT_TRUE(FailsAt(kMinimalScene + "// " + bad, "30:4", "not a text scene file")) << bad;
    EXPECT_NO_THROW(Parse(kMinimalScene + "// caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"));
}

TEST(ParserErrors, SceneStructure) {
    EXPECT_TRUE(FailsAt(Blank(kMinimalScene, {13, 14, 15, 16, 17, 18, 19, 20, 21}), "1:1",
                        "no CAMERA block"));
    EXPECT_TRUE(FailsAt(kMinimalScene + "CAMERA\n", "30:1",
                        "second CAMERA block (the first is at line 13"));
    EXPECT_TRUE(
        FailsAt(Blank(kMinimalScene, {23, 24, 25, 26, 27, 28, 29}), "1:1", "no OBJECT blocks"));
}

TEST(ParserErrors, LoadSceneFiles) {
    const std::filesystem::path dir =
        std::filesystem::path(::testing::TempDir()) / "aperture_parser_load";
    std::filesystem::create_directories(dir);
    const std::string missing = (dir / "no-such-scene.txt").string();
    try {
        LoadScene(missing);
        ADD_FAILURE() << "loaded a missing file";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(missing + ":1:1: error: cannot open scene file '" + missing + "'", 0),
                  0u)
            << what;
    }
    EXPECT_THROW(LoadScene(dir.string()), SceneError);  // a folder is not a scene file
    // A scene file: diagnostics name it as given, OBJ paths resolve against its folder.
    std::ofstream(dir / "tetra.obj") << "v 0 0 0\n";
    const std::string path = (dir / "scene.txt").string();
    std::ofstream(path, std::ios::binary) << WithLine(kMinimalScene, 24, "tetra.obj") + "FOO 1\n";
    const Scene s = LoadScene(path);
    EXPECT_EQ(s.path, path);
    EXPECT_EQ(s.objects[0].meshPath, (dir / "tetra.obj").lexically_normal().generic_string());
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0].rfind(path + ":30:1: warning: unknown key 'FOO'", 0), 0u);
}

}  // namespace
}  // namespace aperture
