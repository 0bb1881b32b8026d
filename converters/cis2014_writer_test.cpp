// Writing any edition as a 2014 file: parse(write(parse(x))) == parse(x), field by field and
// bit for bit, for every edition's scene in scenes/editions/ and the tree's own scenes.
#include "converters/cis2014_writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tracer/scene/parser.h"
#include "tracer/scene/scene_model_compare.h"

namespace aperture {
namespace {

Scene RoundTrip(const Scene& scene, const std::string& dir) {
    const std::string text = WriteCis2014(scene, {.outputDir = dir});
    return ParseSceneText(text, "written.txt", dir);
}

TEST(Cis2014Writer, EveryEditionRoundTripsBitForBit) {
    const std::string dir = APERTURE_SOURCE_DIR "/scenes/editions";
    for (const char* name :
         {"cornell_2014.txt", "cornell_2015.txt", "cornell_2016.txt", "cornell.json"}) {
        SCOPED_TRACE(name);
        const Scene original = LoadScene(dir + "/" + name);
        const Scene again = RoundTrip(original, dir);
        EXPECT_TRUE(again.warnings.empty()) << again.warnings.front();
        testing_util::ExpectSameModel(original, again);
        // The written file is read as the 2014 edition.
        EXPECT_EQ(again.notes.front(),
                  "written.txt: note: 10-line materials and frame keyframes: the 2013-2014 "
                  "edition");
    }
}

TEST(Cis2014Writer, KeyframesDepthOfFieldAndMeshesRoundTrip) {
    const std::string dir = APERTURE_SOURCE_DIR "/scenes";
    for (const char* name : {"sampleScene.txt", "dofScene.txt", "meshes/meshScene.txt"}) {
        SCOPED_TRACE(name);
        const std::string path = dir + "/" + name;
        const Scene original = LoadScene(path);
        const std::string sceneDir = std::filesystem::path(path).parent_path().string();
        testing_util::ExpectSameModel(original, RoundTrip(original, sceneDir));
    }
}

TEST(Cis2014Writer, ValuesThatNeedAllNineDigits) {
    Scene s = LoadScene(APERTURE_SOURCE_DIR "/scenes/editions/cornell.json");
    s.materials[0].rgb = glm::vec3(0.1f, 1.0f / 3.0f, 0.123456789f);
    s.camera.frames[0].eye = glm::vec3(1e-7f, -12345.678f, 3.4e38f);
    s.camera.frames[0].dof = 7.25f;
    s.camera.frames[0].aperture = 1.0f / 7.0f;
    const Scene again = RoundTrip(s, APERTURE_SOURCE_DIR "/scenes/editions");
    testing_util::ExpectSameModel(s, again);
    EXPECT_EQ(again.camera.maxDepth, 8);
}

}  // namespace
}  // namespace aperture
