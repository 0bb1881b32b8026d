// The JSON edition: the base code's schema, the students' common additions, and diagnostics at
// the FILE:LINE:COL of the value they are about.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tracer/scene/parser.h"

namespace aperture {
namespace {

// One value per line, so that positions are easy to cite: line 3 is the material's TYPE.
std::string JsonScene(const std::string& material, const std::string& object = "",
                      const std::string& camera = "") {
    return "{\n"                            // 1
           "  \"Materials\": { \"m\": {\n"  // 2
           "    " +
           material +
           "\n"                                                                     // 3
           "  } },\n"                                                               // 4
           "  \"Camera\": { \"RES\": [80, 60], \"FOVY\": 45, \"ITERATIONS\": 4,\n"  // 5
           "    \"DEPTH\": 5, \"FILE\": \"out\", \"EYE\": [0, 5, 10.5],\n"          // 6
           "    \"LOOKAT\": [0, 5, 0], \"UP\": [0, 1, 0]" +
           camera +
           " },\n"               // 7
           "  \"Objects\": [\n"  // 8
           "    { \"TYPE\": \"sphere\", \"MATERIAL\": \"m\", \"TRANS\": [0, 1, 0], "
           "\"ROTAT\": [0, 0, 0], \"SCALE\": [2, 2, 2] }" +
           object +
           "\n"     // 9
           "  ]\n"  // 10
           "}\n";
}

Scene ParseJson(const std::string& text, ParseOptions options = {}) {
    return ParseSceneText(text, "s.json", "", options);
}

::testing::AssertionResult JsonFailsAt(const std::string& text, const std::string& lineCol,
                                       const std::string& phrase, ParseOptions options = {}) {
    try {
        ParseJson(text, options);
    } catch (const SceneError& e) {
        const std::string what = e.what();
        if (what.rfind("s.json:" + lineCol + ": error: ", 0) != 0 ||
            what.find(phrase) == std::string::npos)
            return ::testing::AssertionFailure() << what;
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "parsed";
}

TEST(JsonScene, BaseTypes) {
    const Scene d = ParseJson(JsonScene(R"("TYPE": "Diffuse", "RGB": [0.5, 0.25, 1])"));
    EXPECT_TRUE(d.warnings.empty());
    EXPECT_EQ(d.materials[0].rgb, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_EQ(d.materials[0].refl + d.materials[0].refr + d.materials[0].emittance, 0.0f);
    const Scene e =
        ParseJson(JsonScene(R"("TYPE": "Emitting", "RGB": [1, 0.5, 1], "EMITTANCE": 5)"));
    EXPECT_EQ(e.materials[0].emittance, 5.0f);
    EXPECT_EQ(e.materials[0].rgb, glm::vec3(1.0f, 0.5f, 1.0f));
    const Scene m =
        ParseJson(JsonScene(R"("TYPE": "Specular", "RGB": [0.9, 0.9, 0.9], "ROUGHNESS": 0)"));
    EXPECT_EQ(m.materials[0].refl, 1.0f);
    EXPECT_EQ(m.materials[0].specRgb, glm::vec3(0.9f));
    EXPECT_TRUE(m.warnings.empty());
    EXPECT_EQ(m.camera.maxDepth, 5);
    EXPECT_EQ(m.camera.iterations, 4);
    EXPECT_EQ(m.objects[0].type, ShapeType::Sphere);
    EXPECT_EQ(m.objects[0].frames[0].scale, glm::vec3(2.0f));
}

TEST(JsonScene, StudentsGlassAndMirrorTypes) {
    const Scene g = ParseJson(JsonScene(R"("TYPE": "Refractive", "RGB": [1, 1, 1], "IOR": 1.33)"));
    EXPECT_EQ(g.materials[0].refr, 1.0f);
    EXPECT_EQ(g.materials[0].ior, 1.33f);
    EXPECT_TRUE(g.warnings.empty());
    EXPECT_EQ(g.notes.at(1),
              "s.json:3:13: note: TYPE 'Refractive' (a fork's type) read as glass (REFR 1, "
              "tinted RGB)");
    for (const char* type : {"Transmissive", "Glass", "Dielectric", "Transparent"}) {
        const Scene s = ParseJson(
            JsonScene(std::string(R"("TYPE": ")") + type + R"(", "RGB": [1, 1, 1], "ETA": 2)"));
        EXPECT_EQ(s.materials[0].refr, 1.0f) << type;
        EXPECT_EQ(s.materials[0].ior, 2.0f) << type;
    }
    const Scene noIor = ParseJson(JsonScene(R"("TYPE": "Glass", "RGB": [1, 1, 1])"));
    EXPECT_EQ(noIor.materials[0].ior, 1.5f);
    const Scene mirror = ParseJson(JsonScene(R"("TYPE": "mirror", "RGB": [1, 0, 0])"));
    EXPECT_EQ(mirror.materials[0].refl, 1.0f);
    EXPECT_EQ(mirror.materials[0].specRgb, glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(JsonScene, RoughnessIsAPhongLobeWithOneWarning) {
    const Scene s =
        ParseJson(JsonScene(R"("TYPE": "Specular", "RGB": [1, 1, 1], "ROUGHNESS": 0.5)"));
    // n = 2 / r^2 - 2 = 6; no diffuse part, the lobe tinted RGB.
    EXPECT_EQ(s.materials[0].specExponent, 6.0f);
    EXPECT_EQ(s.materials[0].refl, 0.0f);
    EXPECT_EQ(s.materials[0].rgb, glm::vec3(0.0f));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0],
              "s.json:3:56: warning: ROUGHNESS has no counterpart in the 2014 model; material "
              "'m' approximated by a Phong lobe of exponent 6 (n = 2 / r^2 - 2)");
}

TEST(JsonScene, WhatTheFormatDoesNotAllowIsRepairedOrStrictlyAnError) {
    // Upper case: the base code's TYPEs are case-sensitive (it would have made this black).
    const std::string upper = JsonScene(R"("TYPE": "DIFFUSE", "RGB": [1, 1, 1])");
    const Scene s = ParseJson(upper);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0],
              "s.json:3:13: warning: TYPE 'DIFFUSE' of material 'm' is not 'Diffuse' (the base "
              "code's TYPEs are case-sensitive); read as Diffuse (an error with --strict)");
    EXPECT_TRUE(JsonFailsAt(upper, "3:13", "TYPE 'DIFFUSE'", {.strict = true}));
    // An unknown TYPE: diffuse, with a warning naming it.
    const Scene marble = ParseJson(JsonScene(R"("TYPE": "Marble", "RGB": [0.5, 0.5, 0.5])"));
    EXPECT_EQ(marble.materials[0].rgb, glm::vec3(0.5f));
    EXPECT_NE(marble.warnings.at(0).find("unknown TYPE 'Marble'"), std::string::npos);
    // No TYPE, but an EMITTANCE: a light.
    const Scene light = ParseJson(JsonScene(R"("RGB": [1, 1, 1], "EMITTANCE": 3)"));
    EXPECT_EQ(light.materials[0].emittance, 3.0f);
    // A texture path where RGB belongs: mid grey.
    const Scene texture = ParseJson(JsonScene(R"("TYPE": "Diffuse", "RGB": "wood.png")"));
    EXPECT_EQ(texture.materials[0].rgb, glm::vec3(0.5f));
    ASSERT_FALSE(texture.warnings.empty());
    EXPECT_NE(texture.warnings.at(0).find("s.json:3:31: warning: RGB of material 'm' names a "
                                          "texture"),
              std::string::npos);
}

TEST(JsonScene, ObjectsOfOtherTypesAndUnknownMaterials) {
    const std::string plane = JsonScene(R"("TYPE": "Diffuse", "RGB": [1, 1, 1])",
                                        ",\n    { \"TYPE\": \"plane\", \"MATERIAL\": \"m\" }");
    const Scene s = ParseJson(plane);
    EXPECT_EQ(s.objects.size(), 1u);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(
        s.warnings[0].rfind("s.json:10:15: warning: unknown object TYPE 'plane' of object 1", 0),
        0u)
        << s.warnings[0];
    EXPECT_TRUE(JsonFailsAt(plane, "10:15", "unknown object TYPE 'plane'", {.strict = true}));
    const std::string unknown =
        JsonScene(R"("TYPE": "Diffuse", "RGB": [1, 1, 1])",
                  ",\n    { \"TYPE\": \"cube\", \"MATERIAL\": \"gold\", \"TRANS\": [0, 0, 0], "
                  "\"ROTAT\": [0, 0, 0], \"SCALE\": [1, 1, 1] }");
    const Scene u = ParseJson(unknown);
    ASSERT_EQ(u.objects.size(), 2u);
    EXPECT_EQ(u.objects[1].material, 0);
    EXPECT_NE(u.warnings.at(0).find("material 'gold' of object 1 is not defined; used 'm'"),
              std::string::npos);
}

TEST(JsonScene, CommentsAndTrailingCommas) {
    std::string text = JsonScene(R"("TYPE": "Diffuse", "RGB": [1, 1, 1],)");
    const Scene s = ParseJson(text);
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0],
              "s.json:3:40: warning: trailing comma (JSON has none); skipped (an error with "
              "--strict)");
    EXPECT_TRUE(JsonFailsAt(text, "3:40", "trailing comma", {.strict = true}));
    const Scene c = ParseJson("// a scene\n" + JsonScene(R"("TYPE": "Diffuse", "RGB": [1, 1, 1])"));
    EXPECT_EQ(c.warnings.at(0).rfind("s.json:1:1: warning: comment (JSON has none)", 0), 0u);
    // What cannot be repaired is an error at its position.
    EXPECT_TRUE(
        JsonFailsAt(JsonScene(R"("TYPE": "Diffuse", "RGB": [1, 1 1])"), "3:37", "not valid JSON"));
    // A number past double range is nlohmann's out_of_range, not a parse_error (the
    // converter fuzzer found it escaping): an error at the number.
    EXPECT_TRUE(JsonFailsAt(JsonScene(R"("TYPE": "Diffuse", "RGB": [1, 3.5e381, 1])"), "3:35",
                            "not valid JSON: number overflow parsing '3.5e381'"));
    EXPECT_TRUE(JsonFailsAt(JsonScene(R"("TYPE": "Diffuse", "RGB": [1, "x", 1])"), "3:35",
                            "RGB of material 'm' is not a number"));
}

TEST(JsonScene, DepthOfFieldSpellingsWithANote) {
    const Scene s = ParseJson(JsonScene(R"("TYPE": "Diffuse", "RGB": [1, 1, 1])", "",
                                        ", \"FOCAL_DISTANCE\": 10, \"LENSRADIUS\": 0.5"));
    EXPECT_TRUE(s.warnings.empty());
    EXPECT_EQ(s.camera.frames[0].dof, 10.0f);
    // The model's aperture: lens radius = 0.5 * APERATURE * tan(FOVY) / RES_y (|VIEW| = 1).
    const float aperture = s.camera.frames[0].aperture;
    EXPECT_NEAR(0.5 * aperture * std::tan(glm::radians(45.0)) / 60.0, 0.5, 1e-6);
    bool noted = false;
    for (const std::string& n : s.notes)
        noted |= n.find("read 'FOCAL_DISTANCE' as the focus distance (Aperture's DOF)") !=
                 std::string::npos;
    EXPECT_TRUE(noted);
}

TEST(JsonScene, MeshesByFileOrAStudentsSpelling) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "aperture_json_mesh";
    std::filesystem::create_directories(dir / "meshes");
    std::ofstream(dir / "meshes" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    for (const char* key : {"FILE", "PATH"}) {
        const std::string text =
            JsonScene(R"("TYPE": "Diffuse", "RGB": [1, 1, 1])",
                      std::string(",\n    { \"TYPE\": \"mesh\", \"") + key +
                          "\": \"../scenes/meshes/tri.obj\", \"MATERIAL\": \"m\", \"TRANS\": "
                          "[0, 0, 0], \"ROTAT\": [0, 0, 0], \"SCALE\": [1, 1, 1] }");
        const Scene s = ParseSceneText(text, "s.json", dir.string());
        ASSERT_EQ(s.objects.size(), 2u);
        EXPECT_EQ(s.objects[1].type, ShapeType::Mesh);
        EXPECT_EQ(s.objects[1].meshPath, (dir / "meshes/tri.obj").generic_string());
        bool found = false;
        for (const std::string& n : s.notes)
            found |= n.find("found '" + (dir / "meshes/tri.obj").generic_string() +
                            "' as meshes/tri.obj in the scene's folder") != std::string::npos;
        EXPECT_TRUE(found) << key;
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aperture

namespace aperture {
namespace {

TEST(JsonScene, TheForksFractionKeysAreReflAndRefr) {
    // A 2025 fork's glass: "Specular" with HAS_REFRACTIVE 1 and an IOR.
    const Scene glass = ParseJson(
        JsonScene(R"("TYPE": "Specular", "RGB": [1, 1, 1], "HAS_REFRACTIVE": 1, "IOR": 1.5)"));
    EXPECT_EQ(glass.materials[0].refr, 1.0f);
    EXPECT_EQ(glass.materials[0].refl, 0.0f);
    EXPECT_EQ(glass.materials[0].ior, 1.5f);
    EXPECT_TRUE(glass.warnings.empty());
    const Scene mix = ParseJson(JsonScene(
        R"("TYPE": "Diffuse", "RGB": [1, 1, 1], "REFLECTIVE": 0.25, "TRANSMISSION": 0.5)"));
    EXPECT_EQ(mix.materials[0].refl, 0.25f);
    EXPECT_EQ(mix.materials[0].refr, 0.5f);
    EXPECT_EQ(mix.materials[0].ior, 1.5f);
}

}  // namespace
}  // namespace aperture

namespace aperture {
namespace {

TEST(JsonScene, TheStudentsSceneOfTheTree) {
    const std::string path = APERTURE_SOURCE_DIR "/scenes/editions/students.json";
    const Scene s = LoadScene(path);
    // Only ROUGHNESS is approximated; everything else the forks wrote has a reading.
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("Phong lobe of exponent 30"), std::string::npos);
    // Materials in name order: brushed, gem, glass, light, white.
    EXPECT_EQ(s.materials[1].refr, 1.0f);
    EXPECT_EQ(s.materials[1].ior, 2.4f);
    EXPECT_EQ(s.materials[2].refr, 1.0f);
    EXPECT_EQ(s.camera.maxDepth, 12);
    EXPECT_EQ(s.camera.frames[0].dof, 14.0f);
    // The build-folder-relative mesh path is found beside the scene's folder.
    EXPECT_EQ(s.objects[4].type, ShapeType::Mesh);
    EXPECT_EQ(s.objects[4].meshPath, APERTURE_SOURCE_DIR "/scenes/meshes/gem.obj");
}

}  // namespace
}  // namespace aperture
