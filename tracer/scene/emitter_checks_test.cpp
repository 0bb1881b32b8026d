#include "tracer/scene/emitter_checks.h"

#include <gtest/gtest.h>

#include "tracer/scene/parser.h"

namespace aperture {
namespace {

std::string Material(int id, const std::string& rgb, float refr, float emittance) {
    return "MATERIAL " + std::to_string(id) + "\nRGB " + rgb +
           "\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR " + std::to_string(refr) +
           "\nREFRIOR 1.5\nSCATTER 0\nABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE " +
           std::to_string(emittance) + "\n\n";
}

std::string Object(int id, const std::string& type, int material, const std::string& trans,
                   const std::string& scale) {
    return "OBJECT " + std::to_string(id) + "\n" + type + "\nmaterial " + std::to_string(material) +
           "\nframe 0\nTRANS " + trans + "\nROTAT 0 0 0\nSCALE " + scale + "\n\n";
}

const std::string kCamera =
    "CAMERA\nRES 8 8\nFOVY 25\nITERATIONS 4\nFILE o.png\nframe 0\nEYE 0 0 10\nVIEW 0 0 -1\nUP 0 1 "
    "0\n\n";

std::vector<std::string> Check(const std::string& text) {
    return BlackImageWarnings(ParseSceneText(text, "t.txt", ""), 0);
}

TEST(BlackImage, AnEmitterNobodyWears) {
    // pr20-simpleScene.txt's case: materials 1 emits, the objects wear 0.
    const auto w = Check(Material(0, "1 1 1", 0, 0) + Material(1, "1 1 1", 0, 5) + kCamera +
                         Object(0, "sphere", 0, "0 0 0", "1 1 1"));
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0],
              "t.txt:1:1: warning: no object wears an emitting material (EMITTANCE > 0); "
              "MATERIAL 1 would emit: nothing lights the scene, the image is black");
    const auto none =
        Check(Material(0, "1 1 1", 0, 0) + kCamera + Object(0, "cube", 0, "0 0 0", "1 1 1"));
    ASSERT_EQ(none.size(), 1u);
    EXPECT_NE(none[0].find("and none is defined"), std::string::npos);
}

TEST(BlackImage, AnEmitterOfBlackRadiance) {
    const auto w =
        Check(Material(0, "0 0 0", 0, 5) + kCamera + Object(0, "cube", 0, "0 0 0", "1 1 1"));
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("RGB 0 0 0"), std::string::npos);
}

TEST(BlackImage, EveryEmitterShutInAnOpaqueBox) {
    const std::string mats =
        Material(0, ".5 .5 .5", 0, 0) + Material(1, "1 1 1", 0, 5) + Material(2, "1 1 1", 1, 0);
    const std::string light = Object(1, "sphere", 1, "0 0 0", "1 1 1");
    const auto w = Check(mats + kCamera + Object(0, "cube", 0, "0 0 0", "3 3 3") + light);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("t.txt:"), std::string::npos);
    EXPECT_NE(w[0].find("every emitter lies inside OBJECT 0 (opaque cube)"), std::string::npos)
        << w[0];
    // Glass around it lets the light out; a box too small to hold it, or one around the camera
    // too, is no enclosure; a second emitter outside the box lights the scene.
    EXPECT_TRUE(Check(mats + kCamera + Object(0, "cube", 2, "0 0 0", "3 3 3") + light).empty());
    EXPECT_TRUE(Check(mats + kCamera + Object(0, "cube", 0, "0 0 0", "3 3 0.8") + light).empty());
    EXPECT_TRUE(Check(mats + kCamera + Object(0, "cube", 0, "0 0 5", "30 30 30") + light).empty());
    EXPECT_TRUE(Check(mats + kCamera + Object(0, "cube", 0, "0 0 0", "3 3 3") + light +
                      Object(2, "cube", 1, "5 0 0", "1 1 1"))
                    .empty());
}

TEST(BlackImage, ALitSceneHasNoWarning) {
    EXPECT_TRUE(Check(Material(0, ".5 .5 .5", 0, 0) + Material(1, "1 1 1", 0, 5) + kCamera +
                      Object(0, "cube", 0, "0 -1 0", "10 .1 10") +
                      Object(1, "sphere", 1, "0 2 0", "1 1 1"))
                    .empty());
}

}  // namespace
}  // namespace aperture
