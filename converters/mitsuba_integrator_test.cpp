#include "converters/mitsuba_integrator.h"

#include <gtest/gtest.h>

#include "converters/mitsuba.h"
#include "converters/test_util.h"

namespace aperture {
namespace {

using namespace converter_test;

std::string Integrator(const std::string& xml) {
    const std::string tag = "<integrator type=\"";
    const size_t at = xml.find(tag);
    return at == std::string::npos
               ? ""
               : xml.substr(at + tag.size(), xml.find('"', at + tag.size()) - at - tag.size());
}

// A glass sphere wearing material 0 and a diffuse floor wearing material 1.
std::string GlassScene(const std::string& absorption, float scatter, float rsct,
                       int sphereMaterial = 0) {
    return MaterialBlock(0, "0 0 0", 0, 1, 1.5f, 0, 0, "1 1 1", absorption, scatter, rsct) +
           MaterialBlock(1, ".5 .5 .5", 0, 0, 0, 0) + CameraBlock(kFrame0) +
           ObjectBlock(0, "sphere", sphereMaterial, "0 0 0", "0 0 0", "2 2 2") +
           ObjectBlock(1, "cube", 1, "0 -2 0", "0 0 0", "10 .1 10");
}

TEST(MitsubaIntegrator, ChromaticMediaGetSpectralMis) {
    EXPECT_EQ(Integrator(ToMitsuba(ParseText(GlassScene(".02 5.1 5.7", 0, 0)), {})), "volpathmis");
    // Scattering with a coloured absorption: the albedo differs between channels too.
    EXPECT_EQ(Integrator(ToMitsuba(ParseText(GlassScene(".2 .5 1", 1, 3)), {})), "volpathmis");
}

TEST(MitsubaIntegrator, GreyMediaKeepVolpath) {
    EXPECT_EQ(Integrator(ToMitsuba(ParseText(GlassScene(".5 .5 .5", 0, 0)), {})), "volpath");
    EXPECT_EQ(Integrator(ToMitsuba(ParseText(GlassScene("0 0 0", 1, 2)), {})), "volpath");
}

TEST(MitsubaIntegrator, OnlyWornMediaCount) {
    // The sample scene defines an absorbing glass (MATERIAL 5) that no object wears.
    const std::string unworn = GlassScene(".02 5.1 5.7", 0, 0, /*sphereMaterial=*/1);
    const std::string xml = ToMitsuba(ParseText(unworn), {});
    EXPECT_EQ(Integrator(xml), "path");
    EXPECT_EQ(xml.find("<medium"), std::string::npos) << xml;
    const Scene sample = LoadScene(std::string(APERTURE_SOURCE_DIR) + "/scenes/sampleScene.txt");
    EXPECT_EQ(Integrator(ToMitsuba(sample, {})), "path");
    const Scene gem = LoadScene(std::string(APERTURE_SOURCE_DIR) + "/scenes/meshes/meshScene.txt");
    EXPECT_EQ(Integrator(ToMitsuba(gem, {})), "volpathmis");
}

TEST(MitsubaIntegrator, TheHeaderSaysWhy) {
    const std::string xml = ToMitsuba(ParseText(GlassScene(".02 5.1 5.7", 0, 0)), {});
    EXPECT_NE(xml.find("Integrator: volpathmis (a medium's coefficients differ"),
              std::string::npos);
}

}  // namespace
}  // namespace aperture
