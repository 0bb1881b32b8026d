#include "converters/povray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "converters/povray_lights.h"
#include "converters/test_util.h"
#include "tracer/util/test_folder.h"

namespace aperture {
namespace {

using namespace converter_test;

std::string SampleScene() {
    return std::string(APERTURE_SOURCE_DIR) + "/scenes/sampleScene.txt";
}

// The first "keyword <x, y, z>" after `from`, as numbers.
glm::vec3 VectorAfter(const std::string& text, const std::string& keyword, size_t from = 0) {
    const std::regex re(keyword + " <([^,]+), ([^,]+), ([^>]+)>");
    std::smatch m;
    const std::string tail = text.substr(from);
    EXPECT_TRUE(std::regex_search(tail, m, re)) << keyword;
    return {std::stof(m[1]), std::stof(m[2]), std::stof(m[3])};
}

TEST(Povray, CameraKeepsTheRightHandedViewUnmirrored) {
    const Scene scene = LoadScene(SampleScene());
    const std::string pov = ToPovray(scene, {});
    // VIEW (0,0,-1), UP (0,1,0): the image's right is world +x (red wall, x = -5, on the left).
    // POV-Ray's left-handed right would be cross(UP, VIEW) = -x.
    const glm::vec3 right = VectorAfter(pov, "right");
    const glm::vec3 up = VectorAfter(pov, "up");
    const float tanHalf = std::tan(glm::radians(25.0f));
    EXPECT_NEAR(right.x, 2.0f * tanHalf, 1e-6f);  // square image: the same extent on both axes
    EXPECT_NEAR(up.y, 2.0f * tanHalf, 1e-6f);
    EXPECT_EQ(VectorAfter(pov, "direction"), glm::vec3(0, 0, -1));
    EXPECT_EQ(VectorAfter(pov, "location"), glm::vec3(0, 4.5f, 12));
}

TEST(Povray, ResolutionChangesTheHorizontalExtentOnly) {
    const Scene scene = LoadScene(SampleScene());
    ConvertOptions o;
    o.width = 200;
    o.height = 100;
    const std::string pov = ToPovray(scene, o);
    const float tanHalf = std::tan(glm::radians(25.0f));
    EXPECT_NEAR(VectorAfter(pov, "right").x, 4.0f * tanHalf, 1e-6f);
    EXPECT_NEAR(VectorAfter(pov, "up").y, 2.0f * tanHalf, 1e-6f);
    EXPECT_NE(pov.find("+W200 +H100"), std::string::npos);
}

TEST(Povray, ObjectMatricesAreTheTracersTransform) {
    const Scene scene = LoadScene(SampleScene());
    const std::string pov = ToPovray(scene, {});
    EXPECT_EQ(Count(pov, "box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5>"),
              6 + 1);  // + the emitter's radiosity twin
    EXPECT_EQ(Count(pov, "sphere { <0, 0, 0>, 0.5"), 3);
    // OBJECT 3: the red wall, TRANS -5 5 0, SCALE .01 10 10, no rotation.
    const size_t at = pov.find("// OBJECT 3 ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_NE(pov.find("matrix <0.01, 0, 0, 0, 10, 0, 0, 0, 10, -5, 5, 0>", at), std::string::npos);
    // OBJECT 0: ROTAT 0 0 90 maps x to y: the first row is the image of the x axis.
    const size_t floor = pov.find("// OBJECT 0 ");
    const std::regex re("matrix <([^,]+), ([^,]+), ([^,]+),");
    std::smatch m;
    const std::string tail = pov.substr(floor);
    ASSERT_TRUE(std::regex_search(tail, m, re));
    EXPECT_NEAR(std::stof(m[1]), 0.0f, 1e-8f);
    EXPECT_NEAR(std::stof(m[2]), 0.01f, 1e-8f);
}

TEST(Povray, MaterialMixtureMapsTermByTerm) {
    const std::string text = MaterialBlock(0, ".5 .6 .7", 0.25f, 0.5f, 1.5f, 0.0f) +
                             CameraBlock(kFrame0) +
                             ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "1 1 1");
    const std::string pov = ToPovray(ParseText(text), {});
    // Remainder weight 0.25; POV-Ray dims diffuse by (1 - transmit) = 0.5, so the pigment is
    // doubled.
    EXPECT_NE(pov.find("rgbt <0.25, 0.3, 0.35, 0.5>"), std::string::npos) << pov;
    EXPECT_NE(pov.find("reflection { rgb <0.25, 0.25, 0.25>, rgb <0.75, 0.75, 0.75> fresnel on } "
                       "conserve_energy"),
              std::string::npos);
    EXPECT_NE(pov.find("interior { ior 1.5"), std::string::npos);
    EXPECT_NE(pov.find("glass mixed with other lobes"), std::string::npos);  // noted as approximate
}

TEST(Povray, PureGlassAndAbsorptionAreExact) {
    const std::string text =
        MaterialBlock(0, "0 0 0", 0.0f, 1.0f, 2.2f, 0.0f, 0.0f, "1 1 1", ".02 5.1 5.7") +
        CameraBlock(kFrame0) + ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "1 1 1");
    const std::string pov = ToPovray(ParseText(text), {});
    EXPECT_NE(pov.find("rgbt <0, 0, 0, 1>"), std::string::npos);
    // exp(-(1 - c) d / D) with D = 1 / 5.7 gives sigma = (1 - c) * 5.7.
    const glm::vec3 fade = VectorAfter(pov, "fade_color rgb");
    EXPECT_NEAR((1.0f - fade.r) * 5.7f, 0.02f, 1e-5f);
    EXPECT_NEAR((1.0f - fade.g) * 5.7f, 5.1f, 1e-5f);
    EXPECT_NEAR(fade.b, 0.0f, 1e-6f);
    EXPECT_NE(pov.find("fade_power 1001"), std::string::npos);
    EXPECT_EQ(pov.find("glass mixed"), std::string::npos);
}

TEST(Povray, SphereEmitterIsAPointOfIntensityPiR2Le) {
    const std::string text = MaterialBlock(0, "1 0.5 0.25", 0, 0, 0, 4.0f) + CameraBlock(kFrame0) +
                             ObjectBlock(0, "sphere", 0, "1 2 3", "0 0 0", "0.2 0.2 0.2");
    const std::string pov = ToPovray(ParseText(text), ConvertOptions{.povMode = PovMode::Direct});
    const size_t light = pov.find("light_source {");
    ASSERT_NE(light, std::string::npos);
    EXPECT_EQ(VectorAfter(pov, "light_source \\{", light), glm::vec3(1, 2, 3));
    // I = pi R^2 Le with R = 0.1; POV colour = I / (2 pi fd^2).
    const glm::vec3 colour = VectorAfter(pov, "rgb", light);
    const double expected =
        3.14159265 * 0.01 * 4.0 / (2.0 * 3.14159265 * kPovFadeDistance * kPovFadeDistance);
    EXPECT_NEAR(colour.r, expected, 1e-5 * expected);
    EXPECT_NEAR(colour.g, 0.5 * expected, 1e-5 * expected);
    EXPECT_NE(pov.find("circular orient"), std::string::npos);
    EXPECT_EQ(pov.find("radiosity {"), std::string::npos);  // direct mode
    EXPECT_NE(pov.find("emission rgb <4, 2, 1>"), std::string::npos);
}

TEST(Povray, CubeEmitterSpotlightsCarryTheFacesPower) {
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 2.0f) + CameraBlock(kFrame0) +
                             ObjectBlock(0, "cube", 0, "0 5 0", "0 0 0", "3 0.5 1.5");
    ConvertOptions o{.povMode = PovMode::Direct};
    o.lightSamples = 4;
    const std::string pov = ToPovray(ParseText(text), o);
    // Cells per edge: ceil(4 * edge / longest edge), at least 2.
    // x faces (y 0.5, z 1.5): 2 x 4; y faces (z 1.5, x 3): 4 x 2; z faces (x 3, y 0.5): 4 x 2.
    EXPECT_EQ(Count(pov, "spotlight point_at"), 2 * 8 + 2 * 8 + 2 * 8);
    // Sum of peak intensities 2 pi fd^2 C over all spotlights = Le * total area.
    double sum = 0.0;
    const std::regex re("light_source \\{ <[^>]+>, rgb <([^,]+),");
    for (auto it = std::sregex_iterator(pov.begin(), pov.end(), re); it != std::sregex_iterator();
         ++it) {
        sum += std::stod((*it)[1]) * 2.0 * 3.14159265358979 * kPovFadeDistance * kPovFadeDistance;
    }
    const double area = 2 * (0.5 * 1.5 + 1.5 * 3 + 3 * 0.5);
    EXPECT_NEAR(sum, 2.0 * area, 1e-4 * area);
    EXPECT_NE(pov.find("radius 90 falloff 90 tightness 1"), std::string::npos);
}

TEST(Povray, EmitterCellsInsideOpaqueObjectsAreLeftOut) {
    // A unit emitter cube half sunk into a slab (y <= 0): its bottom face and the lower row of
    // each side face lie inside the slab and can never light anything outside it.
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 0) +
                             MaterialBlock(1, "1 1 1", 0, 0, 0, 3.0f) + CameraBlock(kFrame0) +
                             ObjectBlock(0, "cube", 0, "0 -1 0", "0 0 0", "4 2 4") +
                             ObjectBlock(1, "cube", 1, "0 0 0", "0 0 0", "1 1 1");
    ConvertOptions o{.povMode = PovMode::Direct};
    o.lightSamples = 2;
    const std::string pov = ToPovray(ParseText(text), o);
    EXPECT_EQ(Count(pov, "spotlight point_at"), 6 * 4 - 4 - 4 * 2);
    const std::regex re("light_source \\{ <[^,]+, ([^,]+),");
    for (auto it = std::sregex_iterator(pov.begin(), pov.end(), re); it != std::sregex_iterator();
         ++it) {
        EXPECT_GT(std::stof((*it)[1]), 0.0f);
    }
}

TEST(Povray, GiModeMatchesTheDiffuseDepth) {
    const Scene scene = LoadScene(SampleScene());
    ConvertOptions o;
    o.maxDepth = 5;
    const std::string pov = ToPovray(scene, o);
    EXPECT_NE(pov.find("recursion_limit 4"), std::string::npos);  // direct light is event 1
    EXPECT_NE(pov.find("max_trace_level 6"), std::string::npos);
    EXPECT_NE(pov.find("no_image no_reflection no_shadow"),
              std::string::npos);  // emitter's radiosity twin
    o.maxDepth = 1;
    EXPECT_EQ(ToPovray(scene, o).find("radiosity {"), std::string::npos);
}

TEST(Povray, DepthOfFieldBecomesAThinLensWithTheSameBlurCone) {
    const std::string frame = "frame 0\nEYE 0 0 10\nVIEW 0 0 -2\nUP 0 1 0\nDOF 8\nAPERATURE 100\n";
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 0) + CameraBlock(frame, "100 100") +
                             ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "1 1 1");
    const std::string pov = ToPovray(ParseText(text), {});
    // Tracer lens radius r = 0.5 * 100 * |VIEW| * tan(25 deg) / 100 at |VIEW| = 2; the cone
    // apex at 8 gives r' = r * 8 / (8 - 2) at the eye; POV's aperture = 4 r'.
    const double r = 0.5 * 100 * 2 * std::tan(25.0 * 3.14159265358979 / 180) / 100;
    const std::regex re("aperture ([0-9.e+-]+)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(pov, m, re));
    EXPECT_NEAR(std::stod(m[1]), 4.0 * r * 8.0 / 6.0, 1e-5);
    EXPECT_EQ(VectorAfter(pov, "focal_point"), glm::vec3(0, 0, 2));
}

TEST(Povray, FrameOutOfRangeThrows) {
    const Scene scene = LoadScene(SampleScene());
    EXPECT_THROW(ToPovray(scene, ConvertOptions{.frame = 1}), std::runtime_error);
}

TEST(Povray, MeshesBecomeMesh2) {
    const std::filesystem::path dir = testing::FreshTestFolder("aperture-povray-");
    std::ofstream(dir / "quad.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 0) + CameraBlock(kFrame0) +
                             ObjectBlock(0, "quad.obj", 0, "0 0 0", "0 0 0", "1 1 1");
    const Scene scene = ParseSceneText(text, "t.txt", dir.string());
    const std::string pov = ToPovray(scene, {});
    // The tracer's ear clipping (TriangulatePolygon): the first corner whose triangle is
    // counter-clockwise and empty is the ear at vertex 0, clipped as (3, 0, 1); (1, 2, 3) remains.
    EXPECT_NE(pov.find("face_indices { 2, <3, 0, 1>, <1, 2, 3> }"), std::string::npos) << pov;
    EXPECT_NE(pov.find("vertex_vectors { 4, <0, 0, 0>"), std::string::npos);
    EXPECT_EQ(pov.find("normal_vectors"), std::string::npos);  // no vn: flat, as the tracer
    std::filesystem::remove_all(dir);
}

TEST(Povray, MeshNormalsAreTheTracersVnNormals) {
    const std::filesystem::path dir = testing::FreshTestFolder("aperture-povray-");
    // A concave pentagon, a square with a notch at vertex 1, numbered so that vertex 0 cannot
    // see vertex 2: a fan from vertex 0 would start with (0, 1, 2), the notch itself. The
    // tracer's ear clipping (TriangulatePolygon) clips the first corner whose triangle is
    // counter-clockwise and holds no other vertex: (4, 0, 1), then (4, 1, 2); (2, 3, 4)
    // remains. Each corner keeps its own vn; vn 0 0 2 is normalised.
    std::ofstream(dir / "notch.obj") << "v 2 2 0\nv 1 1.5 0\nv 0 2 0\nv 0 0 0\nv 2 0 0\n"
                                        "vn 0 0 2\nvn 0 1 0\n"
                                        "f 1//1 2//1 3//2 4//1 5//2\n";
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 0) + CameraBlock(kFrame0) +
                             ObjectBlock(0, "notch.obj", 0, "0 0 0", "0 0 0", "1 1 1");
    const Scene scene = ParseSceneText(text, "t.txt", dir.string());
    const std::string pov = ToPovray(scene, {});
    EXPECT_NE(pov.find("normal_vectors { 2, <0, 0, 1>, <0, 1, 0> }"), std::string::npos) << pov;
    EXPECT_NE(pov.find("face_indices { 3, <4, 0, 1>, <4, 1, 2>, <2, 3, 4> }"), std::string::npos)
        << pov;
    EXPECT_NE(pov.find("normal_indices { 3, <1, 0, 0>, <1, 0, 1>, <1, 0, 1> }"), std::string::npos)
        << pov;
    std::filesystem::remove_all(dir);
}

TEST(Povray, CoincidentSurfacesAreNamed) {
    const std::string text = MaterialBlock(0, ".5 .5 .5", 0, 0, 0, 0) + CameraBlock(kFrame0) +
                             ObjectBlock(0, "cube", 0, "0 1 0", "0 0 0", "2 2 2") +
                             ObjectBlock(1, "cube", 0, "0 1 0", "0 0 0", "2 2 2");
    const std::string pov = ToPovray(ParseText(text), {});
    EXPECT_NE(pov.find("coincident surfaces: OBJECT 1 is the same cube as OBJECT 0"),
              std::string::npos);
}

}  // namespace
}  // namespace aperture
