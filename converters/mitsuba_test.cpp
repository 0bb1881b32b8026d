#include "converters/mitsuba.h"

#include <gtest/gtest.h>

#include <cmath>

#include "converters/scene_mapping.h"
#include "converters/test_util.h"

namespace aperture {
namespace {

using namespace converter_test;

TEST(Mitsuba, SampleSceneCameraAndDepth) {
    const Scene scene = LoadScene(std::string(APERTURE_SOURCE_DIR) + "/scenes/sampleScene.txt");
    ConvertOptions o;
    o.maxDepth = 5;
    o.spp = 64;
    const std::string xml = ToMitsuba(scene, o);
    EXPECT_NE(xml.find("<integer name=\"max_depth\" value=\"6\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<float name=\"fov\" value=\"50\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<string name=\"fov_axis\" value=\"y\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<lookat origin=\"0, 4.5, 12\" target=\"0, 4.5, 11\" up=\"0, 1, 0\"/>"),
              std::string::npos);
    EXPECT_NE(xml.find("<integer name=\"sample_count\" value=\"64\"/>"), std::string::npos);
    EXPECT_EQ(Count(xml, "<shape type=\"cube\">"), 6);
    EXPECT_EQ(Count(xml, "<emitter type=\"area\">"), 1);
    EXPECT_NE(xml.find("<rgb name=\"radiance\" value=\"15, 15, 15\"/>"), std::string::npos);
    // The red wall: TRANS -5 5 0, SCALE .01 10 10, times Mitsuba's cube half-size 0.5.
    EXPECT_NE(xml.find("<matrix value=\"0.005 0 0 -5 0 5 0 5 0 0 5 0 0 0 0 1\"/>"),
              std::string::npos);
}

TEST(Mitsuba, MixtureIsNestedBlendsWithConditionalWeights) {
    const std::string text = MaterialBlock(0, ".5 .5 .5", 0.2f, 0.4f, 1.5f, 0.0f) +
                             CameraBlock(kFrame0) +
                             ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "2 2 2");
    const std::string xml = ToMitsuba(ParseText(text), {});
    // Outer: weight P(mirror) = 0.2 on the conductor; inner: P(glass | not mirror) = 0.5.
    const size_t outer = xml.find("<bsdf type=\"blendbsdf\" id=\"mat0\">");
    ASSERT_NE(outer, std::string::npos) << xml;
    EXPECT_NE(xml.find("<float name=\"weight\" value=\"0.2\"/>", outer), std::string::npos);
    const size_t inner = xml.find("<bsdf type=\"blendbsdf\">", outer);
    ASSERT_NE(inner, std::string::npos);
    const size_t value = xml.find("value=\"", inner) + 7;
    EXPECT_NEAR(std::stod(xml.substr(value, 12)), 0.5, 1e-6);
    EXPECT_NE(xml.find("<float name=\"int_ior\" value=\"1.5\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<float name=\"ext_ior\" value=\"1\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<string name=\"material\" value=\"none\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<float name=\"radius\" value=\"0.5\"/>"), std::string::npos);
}

TEST(Mitsuba, MediaSwitchToVolpath) {
    const std::string text =
        MaterialBlock(0, "0 0 0", 0, 1, 1.3f, 0, 0, "1 1 1", "0.5 1 2", 1.0f, 3.0f) +
        CameraBlock(kFrame0) + ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "2 2 2");
    const std::string xml = ToMitsuba(ParseText(text), {});
    EXPECT_NE(xml.find("<integrator type=\"volpath\">"), std::string::npos);
    EXPECT_NE(xml.find("<rgb name=\"sigma_t\" value=\"3.5, 4, 5\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<rgb name=\"albedo\" value=\"0.85714287, 0.75, 0.6\"/>"), std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<ref name=\"interior\" id=\"medium0\"/>"), std::string::npos);
}

TEST(Mitsuba, PhongBecomesABlendedRoughConductor) {
    const std::string text = MaterialBlock(0, ".3 .3 .3", 0, 0, 0, 0, 18.0f, ".2 .2 .2") +
                             CameraBlock(kFrame0) +
                             ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "2 2 2");
    const std::string xml = ToMitsuba(ParseText(text), {});
    EXPECT_NE(xml.find("roughconductor"), std::string::npos);
    EXPECT_NE(xml.find("<float name=\"alpha\" value=\"" + Num(std::sqrt(2.0 / 20.0)) + "\"/>"),
              std::string::npos);
    EXPECT_NE(xml.find("Approximations"), std::string::npos);
}

}  // namespace
}  // namespace aperture
