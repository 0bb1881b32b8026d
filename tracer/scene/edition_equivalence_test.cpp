// One Cornell box written in the 2014, 2015, 2016-2023 and JSON editions
// (scenes/editions/) parses to the identical scene model: the editions differ in how a scene
// is written, not in what it is.
#include <gtest/gtest.h>

#include <string>

#include "tracer/scene/parser.h"
#include "tracer/scene/scene_model_compare.h"

namespace aperture {
namespace {

const std::string kDir = APERTURE_SOURCE_DIR "/scenes/editions/";

TEST(EditionEquivalence, FourEditionsOfOneSceneGiveIdenticalModels) {
    const Scene reference = LoadScene(kDir + "cornell_2014.txt");
    EXPECT_TRUE(reference.warnings.empty());
    for (const char* name : {"cornell_2015.txt", "cornell_2016.txt", "cornell.json"}) {
        SCOPED_TRACE(name);
        const Scene other = LoadScene(kDir + name);
        EXPECT_TRUE(other.warnings.empty()) << other.warnings.front();
        testing_util::ExpectSameModel(reference, other);
    }
}

TEST(EditionEquivalence, EachFileNamesItsEdition) {
    const struct {
        const char* file;
        const char* note;
    } cases[] = {
        {"cornell_2014.txt", "10-line materials and frame keyframes: the 2013-2014 edition"},
        {"cornell_2015.txt",
         "7-line materials, DEPTH and VIEW without frame lines: the 2015 edition"},
        {"cornell_2016.txt", "7-line materials and LOOKAT: the 2016-2023 edition"},
        {"cornell.json", "a .json file name: the JSON edition (2024 on)"},
    };
    for (const auto& c : cases) {
        const Scene s = LoadScene(kDir + c.file);
        ASSERT_FALSE(s.notes.empty()) << c.file;
        EXPECT_EQ(s.notes.front(), kDir + c.file + ": note: " + c.note);
    }
}

TEST(EditionEquivalence, TheModelHoldsTheBaseCodesValues) {
    const Scene s = LoadScene(kDir + "cornell.json");
    // Materials by name in sorted order: diffuse_green, diffuse_red, diffuse_white, light,
    // specular_white.
    ASSERT_EQ(s.materials.size(), 5u);
    EXPECT_EQ(s.materials[3].rgb, glm::vec3(1.0f));
    EXPECT_EQ(s.materials[3].emittance, 5.0f);
    EXPECT_EQ(s.materials[4].refl, 1.0f);
    EXPECT_EQ(s.materials[4].specRgb, glm::vec3(0.98f));
    EXPECT_EQ(s.objects[6].type, ShapeType::Sphere);
    EXPECT_EQ(s.objects[6].material, 4);
    // LOOKAT 0 5 0 from EYE 0 5 10.5: the view direction, unit length.
    EXPECT_EQ(s.camera.frames[0].view, glm::vec3(0.0f, 0.0f, -1.0f));
    // DEPTH 8: bounces per path, which is Aperture's --max-depth 8 (docs/scene-editions.md).
    EXPECT_EQ(s.camera.maxDepth, 8);
}

}  // namespace
}  // namespace aperture
