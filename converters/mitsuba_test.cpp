#include "converters/mitsuba.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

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
    // Samples and resolution are parameters (mitsuba -D spp=4) defaulting to the converted ones.
    EXPECT_NE(xml.find("<default name=\"spp\" value=\"64\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<integer name=\"sample_count\" value=\"$spp\"/>"), std::string::npos);
    EXPECT_NE(
        xml.find("<default name=\"resx\" value=\"" + std::to_string(scene.camera.width) + "\"/>"),
        std::string::npos);
    EXPECT_NE(
        xml.find("<default name=\"resy\" value=\"" + std::to_string(scene.camera.height) + "\"/>"),
        std::string::npos);
    EXPECT_NE(xml.find("<integer name=\"width\" value=\"$resx\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<integer name=\"height\" value=\"$resy\"/>"), std::string::npos);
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
    // A mirror beside a diffuse remainder is a rough conductor of alpha 1e-4 (Mitsuba's blend of
    // a delta conductor and a smooth lobe is biased), and the header says so.
    EXPECT_NE(xml.find("<bsdf type=\"roughconductor\">"), std::string::npos);
    EXPECT_NE(xml.find("<float name=\"alpha\" value=\"0.0001\"/>"), std::string::npos);
    EXPECT_EQ(xml.find("<bsdf type=\"conductor\">"), std::string::npos);
    EXPECT_NE(xml.find("mirror or glass + diffuse/Phong mixture"), std::string::npos);
    EXPECT_NE(xml.find("<bsdf type=\"roughdielectric\">"), std::string::npos);
    // Only for a material some object wears.
    const std::string unworn = MaterialBlock(0, ".5 .5 .5", 0.2f, 0.4f, 1.5f, 0.0f) +
                               MaterialBlock(1, ".5 .5 .5", 0, 0, 0, 0) + CameraBlock(kFrame0) +
                               ObjectBlock(0, "sphere", 1, "0 0 0", "0 0 0", "2 2 2");
    EXPECT_EQ(ToMitsuba(ParseText(unworn), {}).find("mirror or glass + diffuse/Phong mixture"),
              std::string::npos);
    // A mirror beside glass alone stays a delta conductor.
    const std::string glassy = MaterialBlock(0, ".5 .5 .5", 0.2f, 0.8f, 1.5f, 0.0f) +
                               CameraBlock(kFrame0) +
                               ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "2 2 2");
    const std::string glassyXml = ToMitsuba(ParseText(glassy), {});
    EXPECT_NE(glassyXml.find("<bsdf type=\"conductor\">"), std::string::npos);
    EXPECT_EQ(glassyXml.find("roughconductor"), std::string::npos);
    EXPECT_NE(glassyXml.find("<bsdf type=\"dielectric\">"), std::string::npos);
}

TEST(Mitsuba, MediaSwitchToAVolumetricIntegrator) {
    const std::string text =
        MaterialBlock(0, "0 0 0", 0, 1, 1.3f, 0, 0, "1 1 1", "0.5 1 2", 1.0f, 3.0f) +
        CameraBlock(kFrame0) + ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "2 2 2");
    const std::string xml = ToMitsuba(ParseText(text), {});
    // Chromatic (sigma_a 0.5 1 2): spectral MIS (mitsuba_integrator_test.cpp).
    EXPECT_NE(xml.find("<integrator type=\"volpathmis\">"), std::string::npos);
    // sigma_t = scale * rgb, the rgb a reflectance <= 1 for Mitsuba's parser.
    EXPECT_NE(xml.find("<rgb name=\"sigma_t\" value=\"0.7, 0.8, 1\"/>"), std::string::npos) << xml;
    EXPECT_NE(xml.find("<float name=\"scale\" value=\"5\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<rgb name=\"albedo\" value=\"0.85714287, 0.75, 0.6\"/>"), std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<ref name=\"interior\" id=\"medium0\"/>"), std::string::npos);
}

TEST(Mitsuba, ExtinctionAboveOneAndZeroChannelsStayLoadableAndFinite) {
    // The upstream sample's glass: ABSCOEFF .02 5.1 5.7, and one with a zero channel.
    const std::string text = MaterialBlock(0, "0 0 0", 0, 1, 2.2f, 0, 0, "1 1 1", ".02 5.1 5.7") +
                             MaterialBlock(1, "0 0 0", 0, 1, 1.5f, 0, 0, "1 1 1", "0 1 2") +
                             CameraBlock(kFrame0) +
                             ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "2 2 2") +
                             ObjectBlock(1, "sphere", 1, "3 0 0", "0 0 0", "2 2 2");
    const std::string xml = ToMitsuba(ParseText(text), {});
    EXPECT_NE(xml.find("<rgb name=\"sigma_t\" value=\"" + Num(0.02f / 5.7f) + ", " +
                       Num(5.1f / 5.7f) + ", 1\"/>"),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<float name=\"scale\" value=\"" + Num(5.7f) + "\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<rgb name=\"sigma_t\" value=\"" + Num(1e-6f) + ", 0.5, 1\"/>"),
              std::string::npos);
    EXPECT_NE(xml.find("zero extinction channel"), std::string::npos);
}

TEST(Mitsuba, PhongSplitKeepsBothAlbedos) {
    // materials.txt MATERIAL 3 (blue Phong) folded by the tracer: the blend's weight must
    // leave kd and ks unclamped (the old kd / (1 - pPhong) clamp turned 0.455 into 0.215).
    const Scene scene = LoadScene(std::string(APERTURE_SOURCE_DIR) + "/scenes/materials.txt");
    const MappedMaterial m = MapMaterial(scene.materials[3]);
    ASSERT_GT(m.phongExponent, 0.0f);
    const PhongSplit split = SplitPhongRemainder(m.diffuse, m.phong);
    EXPECT_EQ(split.lostEnergy, 0.0f);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR((1.0f - split.weight) * split.diffuse[c], m.diffuse[c], 1e-6f);
        EXPECT_NEAR(split.weight * split.specular[c], m.phong[c], 1e-6f);
        EXPECT_LE(split.diffuse[c], 1.0f);
        EXPECT_LE(split.specular[c], 1.0f);
    }
    // Where no weight exists (red diffuse 0.9 with blue Phong 0.5), the loss is reported.
    const PhongSplit impossible = SplitPhongRemainder({0.9f, 0, 0}, {0, 0, 0.5f});
    EXPECT_GT(impossible.lostEnergy, 0.0f);
}

TEST(Mitsuba, EllipsoidsBecomeATessellatedSphereUnderTheMatrix) {
    const std::string text = MaterialBlock(0, ".5 .5 .5", 0, 0, 0, 0) + CameraBlock(kFrame0) +
                             ObjectBlock(0, "sphere", 0, "1 2 3", "0 0 0", "2 1 0.5");
    const MitsubaScene out = ToMitsubaScene(ParseText(text), {}, "out");
    ASSERT_EQ(out.sideFiles.size(), 1u);
    EXPECT_EQ(out.sideFiles[0].name, "out.unit_sphere.obj");
    EXPECT_NE(out.xml.find("<string name=\"filename\" value=\"out.unit_sphere.obj\"/>"),
              std::string::npos);
    EXPECT_NE(out.xml.find("<matrix value=\"2 0 0 1 0 1 0 2 0 0 0.5 3 0 0 0 1\"/>"),
              std::string::npos)
        << out.xml;
    // Every vertex on the sphere of radius 0.5, every normal of unit length.
    std::istringstream obj(out.sideFiles[0].text);
    std::string tag;
    int vertices = 0;
    for (std::string line; std::getline(obj, line);) {
        std::istringstream l(line);
        double x, y, z;
        if (l >> tag >> x >> y >> z && (tag == "v" || tag == "vn")) {
            EXPECT_NEAR(std::sqrt(x * x + y * y + z * z), tag == "v" ? 0.5 : 1.0, 1e-6);
            vertices += tag == "v";
        }
    }
    EXPECT_EQ(vertices, 96 * 49);
    // A uniform sphere stays Mitsuba's analytic sphere, with no side file.
    const std::string round = MaterialBlock(0, ".5 .5 .5", 0, 0, 0, 0) + CameraBlock(kFrame0) +
                              ObjectBlock(0, "sphere", 0, "1 2 3", "0 0 0", "2 2 2");
    EXPECT_TRUE(ToMitsubaScene(ParseText(round), {}, "out").sideFiles.empty());
}

TEST(Mitsuba, ClosedEmittersNeedOneSide) {
    // A path meets an emitter and ends, so the inside of a closed one is reached only from a
    // camera inside it: outward (the sample scene's light box, though the ceiling pierces it),
    // or inward around the camera (a furnace), and no approximation to note.
    const Scene sample = LoadScene(std::string(APERTURE_SOURCE_DIR) + "/scenes/sampleScene.txt");
    const std::string xml = ToMitsuba(sample, {});
    EXPECT_EQ(Count(xml, "<emitter type=\"area\">"), 1);
    EXPECT_EQ(xml.find("flip_normals"), std::string::npos);
    EXPECT_EQ(xml.find("one side"), std::string::npos);
    const Scene furnace =
        LoadScene(std::string(APERTURE_SOURCE_DIR) + "/scenes/validation/furnace_diffuse.txt");
    const std::string inward = ToMitsuba(furnace, {});
    EXPECT_EQ(Count(inward, "<boolean name=\"flip_normals\" value=\"true\"/>"), 1);
    EXPECT_NE(inward.find("shines inward only"), std::string::npos);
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

namespace aperture {
namespace {

using namespace converter_test;

std::string WriteTempFile(const std::string& name, const std::string& text) {
    const std::string path = ::testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

TEST(Mitsuba, OpenEmissiveMeshGetsItsBackFacesAsASecondEmitter) {
    const std::string quad =
        WriteTempFile("mitsuba_quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n");
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 2.0f) +
                             MaterialBlock(1, ".5 .5 .5", 0, 0, 0, 0) + CameraBlock(kFrame0) +
                             ObjectBlock(0, "cube", 1, "0 0 -3", "0 0 0", "9 .1 9") +
                             ObjectBlock(1, quad, 0, "0 2 0", "0 0 0", "1 1 1");
    const MitsubaScene out = ToMitsubaScene(ParseText(text), {}, "out");
    EXPECT_EQ(Count(out.xml, "<emitter type=\"area\">"), 2) << out.xml;
    EXPECT_NE(out.xml.find("value=\"out.mesh1.back.obj\""), std::string::npos);
    EXPECT_NE(out.xml.find("open emissive meshes"), std::string::npos);
    ASSERT_EQ(out.sideFiles.size(), 1u);
    EXPECT_EQ(out.sideFiles[0].name, "out.mesh1.back.obj");
    EXPECT_EQ(Count(out.sideFiles[0].text, "\nf "), 2);
    // The emitter's side is its geometric normal's, as in the tracer's triangle test.
    EXPECT_EQ(Count(out.xml, "<boolean name=\"face_normals\" value=\"true\"/>"), 2);
}

TEST(Mitsuba, ClosedEmissiveMeshShinesOutward) {
    const std::string outward =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    const std::string inward =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n";
    for (const bool in : {false, true}) {
        const std::string file =
            WriteTempFile(in ? "mitsuba_in.obj" : "mitsuba_out.obj", in ? inward : outward);
        const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 2.0f) + CameraBlock(kFrame0) +
                                 ObjectBlock(0, file, 0, "0 2 0", "0 0 0", "1 1 1");
        const MitsubaScene out = ToMitsubaScene(ParseText(text), {}, "out");
        EXPECT_EQ(Count(out.xml, "<emitter type=\"area\">"), 1);
        EXPECT_TRUE(out.sideFiles.empty());
        EXPECT_EQ(out.xml.find("flip_normals") != std::string::npos, in) << out.xml;
    }
}

TEST(Mitsuba, GltfMeshIsWrittenAsAnObjBesideTheXml) {
    // One triangle (0,0,0) (1,0,0) (0,1,0): Mitsuba's obj plugin reads no glTF.
    const std::string gltf =
        WriteTempFile("mitsuba_tri.gltf",
                      R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA=", "byteLength": 44}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]})");
    const std::string text = MaterialBlock(0, ".5 .5 .5", 0, 0, 0, 0) + CameraBlock(kFrame0) +
                             ObjectBlock(0, gltf, 0, "0 0 0", "0 0 0", "1 1 1");
    const MitsubaScene out = ToMitsubaScene(ParseText(text), {}, "out");
    ASSERT_EQ(out.sideFiles.size(), 1u);
    EXPECT_EQ(out.sideFiles[0].name, "out.mesh0.obj");
    EXPECT_NE(out.sideFiles[0].text.find("v 1 0 0\n"), std::string::npos);
    EXPECT_NE(out.sideFiles[0].text.find("f 1 2 3\n"), std::string::npos);
    EXPECT_NE(out.xml.find("value=\"out.mesh0.obj\""), std::string::npos);
    EXPECT_EQ(out.xml.find(".gltf\""), std::string::npos);
}

TEST(Mitsuba, CoincidentSurfacesAreNamed) {
    const std::string text = MaterialBlock(0, ".5 .5 .5", 0, 0, 0, 0) +
                             MaterialBlock(1, ".5 .5 .5", 1, 0, 0, 0) + CameraBlock(kFrame0) +
                             ObjectBlock(0, "sphere", 0, "0 1 0", "0 0 0", "2 2 2") +
                             ObjectBlock(1, "sphere", 1, "0 1 0", "0 0 0", "2 2 2");
    const std::string xml = ToMitsuba(ParseText(text), {});
    EXPECT_NE(xml.find("coincident surfaces: OBJECT 1 is the same sphere as OBJECT 0"),
              std::string::npos)
        << xml;
}

}  // namespace
}  // namespace aperture
