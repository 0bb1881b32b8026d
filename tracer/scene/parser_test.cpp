// What the parser accepts: the tolerance cases of the format's real files, warnings for
// ignored keys (and strict mode turning them into errors), aliases, DOF and frames.
// The error cases are in parser_errors_test.cpp.
#include "tracer/scene/parser.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tracer/scene/scene_test_util.h"
#include "tracer/scene/tokenizer.h"

namespace aperture {
namespace {

using testing_util::FailsAt;
using testing_util::kMinimalScene;
using testing_util::Parse;
using testing_util::WithLine;

std::string ReplaceAll(std::string text, const std::string& from, const std::string& to) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

TEST(Parser, MinimalSceneValues) {
    const Scene s = Parse(kMinimalScene);
    EXPECT_TRUE(s.warnings.empty());
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].rgb, glm::vec3(1.0f));
    EXPECT_EQ(s.materials[0].loc.line, 1);
    EXPECT_EQ(s.camera.width, 800);
    EXPECT_EQ(s.camera.height, 600);
    EXPECT_EQ(s.camera.fovyDeg, 25.0f);
    EXPECT_EQ(s.camera.iterations, 16);
    EXPECT_EQ(s.camera.file, "out.png");
    ASSERT_EQ(s.camera.frames.size(), 1u);
    EXPECT_EQ(s.camera.frames[0].eye, glm::vec3(0.0f, 4.5f, 12.0f));
    EXPECT_EQ(s.camera.frames[0].loc.line, 18);
    EXPECT_EQ(s.camera.frames[0].dof, 0.0f);
    ASSERT_EQ(s.objects.size(), 1u);
    const Object& o = s.objects[0];
    EXPECT_EQ(o.type, ShapeType::Cube);
    EXPECT_EQ(o.loc.file, "t.txt");
    EXPECT_EQ(o.loc.line, 23);
    EXPECT_EQ(o.loc.column, 1);
    ASSERT_EQ(o.frames.size(), 1u);
    EXPECT_EQ(o.frames[0].translate, glm::vec3(1, 2, 3));
    EXPECT_EQ(o.frames[0].rotateDeg, glm::vec3(0, 0, 90));
    EXPECT_EQ(o.frames[0].scale, glm::vec3(1, 2, 3));
}

TEST(Parser, CommentsAnywhere) {
    std::string text = WithLine(kMinimalScene, 1, "MATERIAL 0 \t//white diffuse");
    text = WithLine(text, 2, "RGB 1 1 1 // .15 .48 .09");
    text = WithLine(text, 12, "// a comment line between blocks");
    text = WithLine(text, 22, "   // indented comment");
    text = WithLine(text, 24, "cube // floor");  // the base code's strcmp rejected this
    text = WithLine(text, 25, "material 0//no space before the comment");
    text = WithLine(text, 26, "frame 0 //first keyframe");
    text += "//OBJECT 1\n//cube\n";  // commented-out block at the end (pr16, pr18)
    const Scene s = Parse(text);
    EXPECT_TRUE(s.warnings.empty()) << s.warnings[0];
    EXPECT_EQ(s.objects.at(0).type, ShapeType::Cube);
    EXPECT_EQ(s.objects.size(), 1u);
}

TEST(Parser, BlankAndWhitespaceLinesInsideBlocks) {
    // Edited bottom-up so that each edit's line number is still the minimal scene's.
    std::string text = WithLine(kMinimalScene, 26, "frame 0\n \n\t\n");
    text = WithLine(text, 18, "frame 0\n\n");
    text = WithLine(text, 2, "\nRGB 1 1 1\n   \t ");
    const Scene s = Parse(text);
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_EQ(s.objects.at(0).frames.at(0).scale, glm::vec3(1, 2, 3));
}

TEST(Parser, LineEndingsCrLfAndLoneCr) {
    const std::string crlf = ReplaceAll(kMinimalScene, "\n", "\r\n");
    const std::string cr = ReplaceAll(kMinimalScene, "\n", "\r");
    EXPECT_EQ(Parse(crlf).objects.at(0).frames.at(0).scale, glm::vec3(1, 2, 3));
    EXPECT_EQ(Parse(cr).objects.at(0).frames.at(0).scale, glm::vec3(1, 2, 3));
    // Line numbers still count one per ending.
    EXPECT_TRUE(FailsAt(ReplaceAll(WithLine(kMinimalScene, 27, "TRANS 1 x 3"), "\n", "\r"), "27:9",
                        "malformed number 'x'"));
    EXPECT_TRUE(FailsAt(ReplaceAll(WithLine(kMinimalScene, 27, "TRANS 1 x 3"), "\n", "\r\n"),
                        "27:9", "malformed number 'x'"));
}

TEST(Parser, TabsTrailingSpacesNoFinalNewline) {
    std::string text = WithLine(kMinimalScene, 27, "TRANS\t\t1 2 3   \t");
    text.pop_back();  // no final newline after "SCALE 1 2 3"
    const Scene s = Parse(text);
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_EQ(s.objects.at(0).frames.at(0).scale, glm::vec3(1, 2, 3));
    // A tab counts as one column: "TRANS", tab, tab, "1", space, then 'x' at column 10.
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 27, "TRANS\t\t1 x 3"), "27:10", "'x'"));
}

TEST(Parser, Utf8ByteOrderMark) {
    EXPECT_EQ(Parse("\xEF\xBB\xBF" + kMinimalScene).materials.size(), 1u);
    // The mark is not a column: the id of "MATERIAL 1" is still at column 10.
    EXPECT_TRUE(FailsAt("\xEF\xBB\xBF" + WithLine(kMinimalScene, 1, "MATERIAL 1"), "1:10",
                        "out of order", {.strict = true}));
}

TEST(Parser, ColumnsCountCodePoints) {
    // "FILE café.bmp x": é is two bytes but one column, so 'x' is at column 15.
    const Scene s = Parse(WithLine(kMinimalScene, 17, "FILE caf\xC3\xA9.bmp x"));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0].rfind("t.txt:17:15: warning: extra tokens after FILE", 0), 0u)
        << s.warnings[0];
    EXPECT_EQ(s.camera.file, "caf\xC3\xA9.bmp");
}

TEST(Parser, KeysInAnyOrder) {
    const std::string text =
        "MATERIAL 0\nEMITTANCE 2\nRSCTCOEFF 0\nABSCOEFF 0 0 0\nSCATTER 0\nREFRIOR 1.5\n"
        "REFR 0.25\nREFL 0.5\nSPECRGB 1 1 1\nSPECEX 0\nRGB .5 .5 .5\n"
        "OBJECT 0\nmaterial 0\nsphere\n";  // broken on purpose below: type line after material
    EXPECT_TRUE(FailsAt(text, "12:1", "missing its type line"));
    const std::string ok =
        "OBJECT 0\nsphere\nframe 0\nSCALE 2 2 2\nROTAT 0 0 0\nTRANS 0 1 0\nmaterial 0\n"
        "CAMERA\nframe 0\nUP 0 1 0\nVIEW 0 0 -1\nEYE 0 0 5\nFILE a.png\nITERATIONS 4\n"
        "FOVY 30\nRES 4 4\n"
        "MATERIAL 0\nEMITTANCE 2\nRSCTCOEFF 0\nABSCOEFF 0 0 0\nSCATTER 0\nREFRIOR 1.5\n"
        "REFR 0.25\nREFL 0.5\nSPECRGB 1 1 1\nSPECEX 0\nRGB .5 .5 .5\n";
    const Scene s = Parse(ok);
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_EQ(s.materials.at(0).emittance, 2.0f);
    EXPECT_EQ(s.materials.at(0).refl, 0.5f);
    EXPECT_EQ(s.materials.at(0).ior, 1.5f);
    EXPECT_EQ(s.camera.width, 4);
    EXPECT_EQ(s.camera.frames.at(0).eye, glm::vec3(0, 0, 5));
    EXPECT_EQ(s.objects.at(0).frames.at(0).scale, glm::vec3(2));
    EXPECT_EQ(s.objects.at(0).type, ShapeType::Sphere);
}

TEST(Parser, NumberForms) {
    std::string text = WithLine(kMinimalScene, 2, "RGB .63 -0 +2");
    text = WithLine(text, 27, "TRANS 1e-3 -.5 2.");
    const Scene s = Parse(text);
    EXPECT_EQ(s.materials[0].rgb, glm::vec3(0.63f, 0.0f, 2.0f));
    EXPECT_EQ(s.objects[0].frames[0].translate, glm::vec3(0.001f, -0.5f, 2.0f));
    EXPECT_EQ(ParseReal("1E+2"), 100.0);
    for (const char* bad : {"1.5.5", "nan", "NaN", "inf", "-inf", "infinity", "1e", "abc", "",
                            "0x10", "1,5", "++1", "+-1", "1e999", "."})
        EXPECT_FALSE(ParseReal(bad).has_value()) << bad;
    EXPECT_EQ(ParseInt("+800"), 800);
    EXPECT_EQ(ParseInt("-3"), -3);
    for (const char* bad : {"800.5", "8e2", "", "+", "+-3", "99999999999", "12a"})
        EXPECT_FALSE(ParseInt(bad).has_value()) << bad;
}

TEST(Parser, SpecxAlias) {
    const Scene s = Parse(WithLine(kMinimalScene, 3, "SPECX 7"));
    EXPECT_EQ(s.materials[0].specExponent, 7.0f);
    EXPECT_TRUE(s.warnings.empty());
    // SPECX and SPECEX are one key: both is a duplicate.
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 3, "SPECEX 1\nSPECX 7"), "4:1", "duplicate SPECX"));
}

TEST(Parser, DofStaticAndPerFrame) {
    // Static DOF/APERATURE serve every frame without its own; frame 1 overrides both.
    std::string text = WithLine(kMinimalScene, 17, "FILE out.png\nDOF 12\nAPERATURE 1500");
    text = ReplaceAll(text, "UP 0 1 0\n",
                      "UP 0 1 0\nframe 1\nEYE 0 4.5 10\nVIEW 0 0 -1\nUP 0 1 0\nDOF 8\n"
                      "APERATURE 0\nframe 2\nEYE 1 1 1\nVIEW 0 0 -1\nUP 0 1 0\nAPERATURE 3\n");
    const Scene s = Parse(text);
    ASSERT_EQ(s.camera.frames.size(), 3u);
    EXPECT_EQ(s.camera.frames[0].dof, 12.0f);
    EXPECT_EQ(s.camera.frames[0].aperture, 1500.0f);
    EXPECT_EQ(s.camera.frames[1].dof, 8.0f);
    EXPECT_EQ(s.camera.frames[1].aperture, 0.0f);
    EXPECT_EQ(s.camera.frames[2].dof, 12.0f);
    EXPECT_EQ(s.camera.frames[2].aperture, 3.0f);
    EXPECT_EQ(s.camera.frames[2].eye, glm::vec3(1.0f));
    // pr15's form: only per frame.
    const Scene p = Parse(WithLine(kMinimalScene, 21, "UP 0 1 0\nDOF 12\nAPERATURE 1500"));
    EXPECT_EQ(p.camera.frames[0].dof, 12.0f);
    EXPECT_EQ(p.camera.frames[0].aperture, 1500.0f);
}

TEST(Parser, ObjectsWithFewerFramesHoldTheLast) {
    const std::string text =
        WithLine(kMinimalScene, 21,
                 "UP 0 1 0\nframe 1\nEYE 0 4.5 11\nVIEW 0 0 -1\nUP 0 1 0\nframe 2\n"
                 "EYE 0 4.5 10\nVIEW 0 0 -1\nUP 0 1 0");
    const std::string twoFrames = text + "frame 1\nTRANS 5 5 5\nROTAT 0 0 0\nSCALE 1 1 1\n";
    const Scene s = Parse(twoFrames);
    EXPECT_TRUE(s.warnings.empty());
    ASSERT_EQ(s.camera.frames.size(), 3u);
    const Object& o = s.objects.at(0);
    ASSERT_EQ(o.frames.size(), 2u);
    EXPECT_EQ(o.FrameAt(0).translate, glm::vec3(1, 2, 3));
    EXPECT_EQ(o.FrameAt(1).translate, glm::vec3(5));
    EXPECT_EQ(o.FrameAt(2).translate, glm::vec3(5));  // held
}

TEST(Parser, ObjectWithMoreFramesThanCameraWarns) {
    const std::string text =
        kMinimalScene +
        "frame 1\nTRANS 5 5 5\nROTAT 0 0 0\nSCALE 1 1 1\nframe 2\nTRANS 6 6 6\n"
        "ROTAT 0 0 0\nSCALE 1 1 1\n";
    const Scene s = Parse(text);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0],
              "t.txt:30:1: warning: OBJECT 0 has 3 frames but the camera has 1; frames from 1 on "
              "are never rendered");
    EXPECT_TRUE(FailsAt(text, "30:1", "has 3 frames", {.strict = true}));
}

TEST(Parser, ExtraTrailingTokensWarn) {
    const Scene s = Parse(WithLine(kMinimalScene, 27, "TRANS 1 2 3 4 five // six"));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], "t.txt:27:13: warning: extra tokens after TRANS ignored: '4 five'");
    EXPECT_EQ(s.objects[0].frames[0].translate, glm::vec3(1, 2, 3));
    // Headers and type lines too.
    EXPECT_EQ(Parse(WithLine(kMinimalScene, 23, "OBJECT 0 floor")).warnings.size(), 1u);
    EXPECT_EQ(Parse(WithLine(kMinimalScene, 24, "cube big")).warnings.size(), 1u);
    EXPECT_EQ(Parse(WithLine(kMinimalScene, 13, "CAMERA main")).warnings.size(), 1u);
}

TEST(Parser, UnknownKeysWarn) {
    const Scene s = Parse(WithLine(kMinimalScene, 8, "SCATTER 0\n  GLOSS 3"));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], "t.txt:9:3: warning: unknown key 'GLOSS' in MATERIAL 0; ignored");
    const Scene c = Parse(WithLine(kMinimalScene, 19, "EYE 0 4.5 12\nTARGET 0 0 0"));
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_EQ(c.warnings[0],
              "t.txt:20:1: warning: unknown key 'TARGET' in frame 0 of CAMERA; "
              "ignored");
    const Scene o = Parse(WithLine(kMinimalScene, 25, "material 0\nshiny"));
    ASSERT_EQ(o.warnings.size(), 1u);
    EXPECT_NE(o.warnings[0].find("t.txt:26:1: warning: unknown key 'shiny' in OBJECT 0"),
              std::string::npos);
}

TEST(Parser, ForkDofSpellingsNameTheSupportedKeys) {
    for (const char* key : {"APERTURE", "FOCAL", "FOCALLEN", "FOCALLENGTH", "APER", "APTR", "FOCL",
                            "DOFL", "DOFR", "DOF_DIST", "DOF_APER"}) {
        const Scene s =
            Parse(WithLine(kMinimalScene, 16, std::string("ITERATIONS 16\n") + key + " 3"));
        ASSERT_EQ(s.warnings.size(), 1u) << key;
        const std::string& w = s.warnings[0];
        EXPECT_EQ(w.rfind("t.txt:17:1: warning: '" + std::string(key) + "' in CAMERA", 0), 0u) << w;
        EXPECT_NE(w.find("supported keys are DOF"), std::string::npos) << w;
        EXPECT_NE(w.find("APERATURE"), std::string::npos) << w;
        EXPECT_EQ(s.camera.frames[0].aperture, 0.0f);
    }
}

TEST(Parser, OtherForkKeysAreNotSupported) {
    struct Case {
        int line;
        const char* text;
        const char* where;
    };
    for (const Case& c : {Case{21, "UP 0 1 0\nDEPTH 8", "frame 0 of CAMERA"},
                          Case{8, "SCATTER 0\nDIFFCOE 1", "MATERIAL 0"},
                          Case{8, "SCATTER 0\nTEXTURE NULL", "MATERIAL 0"},
                          Case{25, "material 0\ntexture -1", "OBJECT 0"},
                          Case{25, "material 0\nBUMPMATERIAL 2", "OBJECT 0"},
                          Case{27, "TRANS 1 2 3\nMBV 1 0 0", "frame 0 of OBJECT 0"},
                          Case{27, "TRANS 1 2 3\nMAP tex.bmp", "frame 0 of OBJECT 0"},
                          Case{27, "TRANS 1 2 3\nBUMP bump.bmp", "frame 0 of OBJECT 0"}}) {
        const Scene s = Parse(WithLine(kMinimalScene, c.line, c.text));
        ASSERT_EQ(s.warnings.size(), 1u) << c.text;
        const std::string at = "t.txt:" + std::to_string(c.line + 1) + ":1: warning: ";
        EXPECT_EQ(s.warnings[0].rfind(at, 0), 0u) << s.warnings[0];
        EXPECT_NE(s.warnings[0].find(std::string(c.where) + " (a fork's extension) is not "
                                                            "supported and ignored"),
                  std::string::npos)
            << s.warnings[0];
    }
}

TEST(Parser, TextureBlockIsIgnoredWithOneWarning) {
    // pr18: a top-level TEXTURE block, told from pr19's TEXTURE material key by its FILE line.
    const Scene s = Parse(WithLine(kMinimalScene, 12, "\nTEXTURE 0\nFILE map.bmp\n"));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0].rfind("t.txt:13:1: warning: TEXTURE blocks", 0), 0u) << s.warnings[0];
    EXPECT_EQ(s.camera.file, "out.png");
}

TEST(Parser, UnknownTopLevelLineWarns) {
    const Scene s = Parse("hello world\n" + kMinimalScene);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0].rfind("t.txt:1:1: warning: unexpected line 'hello'", 0), 0u);
}

TEST(Parser, WarningsComeInFileOrder) {
    std::string text = WithLine(kMinimalScene, 8, "SCATTER 0\nFOO 1");
    text += "frame 1\nTRANS 5 5 5\nROTAT 0 0 0\nSCALE 1 1 1\nBAR 2\n";
    const Scene s = Parse(text);
    ASSERT_EQ(s.warnings.size(), 3u);
    EXPECT_NE(s.warnings[0].find(":9:1:"), std::string::npos);
    EXPECT_NE(s.warnings[1].find(":31:1:"), std::string::npos);  // the extra frame, found last
    EXPECT_NE(s.warnings[2].find(":35:1:"), std::string::npos);
}

TEST(Parser, StrictTurnsEachWarningIntoTheSameError) {
    for (const std::string& text :
         {WithLine(kMinimalScene, 8, "SCATTER 0\nFOO 1"),
          WithLine(kMinimalScene, 27, "TRANS 1 2 3 4"),
          WithLine(kMinimalScene, 16, "ITERATIONS 16\nFOCAL 3"), "junk\n" + kMinimalScene,
          WithLine(kMinimalScene, 12, "TEXTURE 0\nFILE a.bmp")}) {
        const Scene lenient = Parse(text);
        ASSERT_EQ(lenient.warnings.size(), 1u);
        std::string expected = lenient.warnings[0];
        expected.replace(expected.find(": warning: "), 11, ": error: ");
        try {
            Parse(text, {.strict = true});
            ADD_FAILURE() << "strict mode accepted: " << lenient.warnings[0];
        } catch (const SceneError& e) {
            EXPECT_EQ(std::string(e.what()), expected);
        }
    }
    EXPECT_NO_THROW(Parse(kMinimalScene, {.strict = true}));
}

class MeshFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::path(::testing::TempDir()) / "aperture_parser_mesh";
        std::filesystem::create_directories(dir_ / "meshes");
        std::ofstream(dir_ / "tetra.obj") << "v 0 0 0\n";
        std::ofstream(dir_ / "meshes" / "gem.obj") << "v 0 0 0\n";
    }
    Scene ParseType(const std::string& typeLine) {
        return ParseSceneText(WithLine(kMinimalScene, 24, typeLine), "t.txt", dir_.string());
    }
    std::filesystem::path dir_;
};

TEST_F(MeshFiles, PathsResolveAgainstTheSceneFolder) {
    for (const char* line : {"tetra.obj", "mesh tetra.obj", "tetra.obj // comment"}) {
        const Scene s = ParseType(line);
        EXPECT_EQ(s.objects[0].type, ShapeType::Mesh);
        EXPECT_EQ(s.objects[0].meshPath, (dir_ / "tetra.obj").lexically_normal().generic_string());
        EXPECT_TRUE(s.warnings.empty());
    }
    const Scene win = ParseType("meshes\\gem.obj");  // backslashes become '/'
    EXPECT_EQ(win.objects[0].meshPath,
              (dir_ / "meshes/gem.obj").lexically_normal().generic_string());
    const Scene up = ParseType("meshes/../tetra.obj");
    EXPECT_EQ(up.objects[0].meshPath, (dir_ / "tetra.obj").lexically_normal().generic_string());
}

TEST_F(MeshFiles, ForkMeshLinesAfterABareMeshTypeLine) {
    // 2015-2017 forks: `mesh`, then the path on its own line or after FILE / OBJFILE.
    for (const char* lines :
         {"mesh\ntetra.obj", "mesh\nFILE tetra.obj", "mesh\nOBJFILE tetra.obj"}) {
        const Scene s = ParseSceneText(WithLine(kMinimalScene, 24, lines), "t.txt", dir_.string());
        EXPECT_EQ(s.objects[0].type, ShapeType::Mesh) << lines;
        EXPECT_EQ(s.objects[0].meshPath, (dir_ / "tetra.obj").lexically_normal().generic_string());
    }
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 24, "mesh"), "24:1",
                        "OBJECT 0 is a mesh without a path", {}, dir_.string()));
}

TEST_F(MeshFiles, MissingObjIsAnErrorAtTheTypeLine) {
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 24, "mesh missing.obj"), "24:6",
                        "OBJ file 'missing.obj' not found (looked for '" +
                            (dir_ / "missing.obj").generic_string() + "' and 16 more places",
                        {}, dir_.string()));
    // A Windows path with spaces is the whole line; what is not there is an error at its start.
    EXPECT_TRUE(FailsAt(WithLine(kMinimalScene, 24, "C:\\My Files\\nothere.obj"), "24:1",
                        "OBJ file 'C:\\My Files\\nothere.obj' not found (looked for '" +
                            (dir_ / "My Files/nothere.obj").generic_string(),
                        {}, dir_.string()));
}

}  // namespace
}  // namespace aperture
