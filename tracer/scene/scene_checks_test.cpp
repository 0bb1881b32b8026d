#include "tracer/scene/scene_checks.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tracer/scene/parser.h"
#include "tracer/scene/scene_test_util.h"

namespace aperture {
namespace {

using testing_util::kMinimalScene;
using testing_util::WithLine;

// The minimal scene (eye at (0, 4.5, 12)) with OBJECT 0 replaced by `type` and `frame`.
Scene WithObject(const std::string& type, const std::string& trans, const std::string& rotat,
                 const std::string& scale, const std::string& baseDir = "") {
    std::string text = WithLine(kMinimalScene, 24, type);
    text = WithLine(text, 27, "TRANS " + trans);
    text = WithLine(text, 28, "ROTAT " + rotat);
    text = WithLine(text, 29, "SCALE " + scale);
    return ParseSceneText(text, "t.txt", baseDir);
}

TEST(EyeInsideObject, SphereAroundTheEye) {
    const Scene s = WithObject("sphere", "0 4.5 12.3", "0 0 0", "1 1 1");
    const std::vector<std::string> w = EyeInsideObjectWarnings(s, 0);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0],
              "t.txt:23:1: warning: the camera eye (0, 4.5, 12) of frame 0 is inside "
              "OBJECT 0 (sphere); every primary ray starts inside it");
    // Radius 0.5: 0.6 away is outside, unless the sphere is stretched along z.
    EXPECT_TRUE(
        EyeInsideObjectWarnings(WithObject("sphere", "0 4.5 12.6", "0 0 0", "1 1 1"), 0).empty());
    EXPECT_EQ(
        EyeInsideObjectWarnings(WithObject("sphere", "0 4.5 12.6", "0 0 0", "1 1 1.4"), 0).size(),
        1u);
}

TEST(EyeInsideObject, ScaledRotatedCube) {
    // A rod 4 long and 0.2 thick, centred 1.41 from the eye along (1, 1, 0): rotated 45 degrees
    // about z it runs through the eye; rotated -45 degrees it runs across, missing it.
    EXPECT_EQ(
        EyeInsideObjectWarnings(WithObject("cube", "-1 3.5 12", "0 0 45", "4 .2 .2"), 0).size(),
        1u);
    EXPECT_TRUE(
        EyeInsideObjectWarnings(WithObject("cube", "-1 3.5 12", "0 0 -45", "4 .2 .2"), 0).empty());
    // Unrotated, the rod lies along x, 1 below the eye.
    EXPECT_TRUE(
        EyeInsideObjectWarnings(WithObject("cube", "-1 3.5 12", "0 0 0", "4 .2 .2"), 0).empty());
    // Negative scale (a mirror) still contains the eye.
    EXPECT_EQ(
        EyeInsideObjectWarnings(WithObject("cube", "0 4.5 12", "10 20 30", "-1 1 1"), 0).size(),
        1u);
}

TEST(EyeInsideObject, OutsideEverything) {
    const Scene s = testing_util::Parse(kMinimalScene);
    EXPECT_TRUE(EyeInsideObjectWarnings(s, 0).empty());
    EXPECT_THROW(EyeInsideObjectWarnings(s, 1), std::out_of_range);
}

TEST(EyeInsideObject, MeshesAreSkipped) {
    const std::filesystem::path dir =
        std::filesystem::path(::testing::TempDir()) / "aperture_checks_mesh";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "m.obj") << "v 0 0 0\n";
    const Scene s = WithObject("m.obj", "0 4.5 12", "0 0 0", "10 10 10", dir.string());
    ASSERT_EQ(s.objects[0].type, ShapeType::Mesh);
    EXPECT_TRUE(EyeInsideObjectWarnings(s, 0).empty());
}

TEST(EyeInsideObject, UsesTheFramesEyeAndTheObjectsHeldFrame) {
    // Camera frame 1 moves the eye into the (single-frame, so held) cube at (1, 2, 3).
    std::string text =
        WithLine(kMinimalScene, 21, "UP 0 1 0\nframe 1\nEYE 1 2 3\nVIEW 0 0 -1\nUP 0 1 0");
    const Scene s = testing_util::Parse(text);
    EXPECT_TRUE(EyeInsideObjectWarnings(s, 0).empty());
    const std::vector<std::string> w = EyeInsideObjectWarnings(s, 1);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("t.txt:27:1: warning: the camera eye (1, 2, 3) of frame 1 is inside "
                        "OBJECT 0 (cube)"),
              std::string::npos)
        << w[0];
}

}  // namespace
}  // namespace aperture

namespace aperture {
namespace {

TEST(EyeInsideObject, WithDepthOfFieldTheImagePlaneCounts) {
    // pr15's light box around the eye: with DOF the rays start on the image plane, |VIEW|
    // in front of the eye and outside the box, so nothing is wrong.
    const Scene dof = LoadScene(APERTURE_SOURCE_DIR "/scenes/dofScene.txt");
    EXPECT_TRUE(EyeInsideObjectWarnings(dof, 0).empty());
    Scene pinhole = dof;
    pinhole.camera.frames[0].dof = 0.0f;
    const auto warnings = EyeInsideObjectWarnings(pinhole, 0);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("the camera eye (0, 4.5, 12) of frame 0 is inside OBJECT 9"),
              std::string::npos)
        << warnings[0];
}

TEST(CoincidentObjects, SameSphereTwiceIsNamedOnceAtTheLaterObject) {
    const std::string sphere = "\nOBJECT 1\nsphere\nmaterial 0\nframe 0\nTRANS 0 1 0\n";
    // A sphere rotated is the same sphere; scaled or moved it is not.
    const std::string text =
        kMinimalScene + sphere + "ROTAT 0 0 0\nSCALE 2 2 2\n" +
        "\nOBJECT 2\nsphere\nmaterial 0\nframe 0\nTRANS 0 1 0\n" + "ROTAT 10 20 30\nSCALE 2 2 2\n" +
        "\nOBJECT 3\nsphere\nmaterial 0\nframe 0\nTRANS 0 1 0\n" + "ROTAT 0 0 0\nSCALE 2 2 2.01\n";
    const std::vector<std::string> w =
        CoincidentObjectWarnings(ParseSceneText(text, "t.txt", ""), 0);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(
        w[0].rfind("t.txt:39:1: warning: OBJECT 2 is the same sphere as OBJECT 1 in frame 0", 0),
        0u)
        << w[0];
}

TEST(CoincidentObjects, CubesCompareTheirWholeMatrix) {
    const std::string cube = "\nOBJECT 1\ncube\nmaterial 0\nframe 0\nTRANS 1 2 3\n";
    const Scene same =
        ParseSceneText(kMinimalScene + cube + "ROTAT 0 0 90\nSCALE 1 2 3\n", "t.txt", "");
    EXPECT_EQ(CoincidentObjectWarnings(same, 0).size(), 1u);
    const Scene turned =
        ParseSceneText(kMinimalScene + cube + "ROTAT 0 0 45\nSCALE 1 2 3\n", "t.txt", "");
    EXPECT_TRUE(CoincidentObjectWarnings(turned, 0).empty());
    EXPECT_THROW(CoincidentObjectWarnings(same, 1), std::out_of_range);
}

}  // namespace
}  // namespace aperture
