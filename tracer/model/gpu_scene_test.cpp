#include "tracer/model/gpu_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tracer/scene/parser.h"

namespace aperture {
namespace {

TEST(BuildGpuScene, SampleSceneLightIsTheOnlyEmitterWithExactFaceAreas) {
    const Scene scene = LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
    const GpuSceneData data = BuildGpuScene(scene, 0);
    ASSERT_EQ(data.shapes.size(), 9u);
    ASSERT_EQ(data.emitters.size(), 1u);
    const gpu::GpuEmitter& light = data.emitters[0];
    EXPECT_EQ(light.info.x, 8u);  // OBJECT 8
    EXPECT_EQ(data.shapes[8].info.z, 0u);
    EXPECT_EQ(data.shapes[0].info.z, gpu::kNoEmitter);
    // SCALE .3 3 3: faces 3x3 (two), 0.3x3 (four) -> 2*9 + 4*0.9 = 21.6.
    EXPECT_NEAR(light.faceCdf1.z, 21.6f, 1e-4f);
    EXPECT_NEAR(light.faceCdf0.y, 18.0f / 21.6f, 1e-5f);  // the +-x faces (object) come first
    EXPECT_FLOAT_EQ(light.faceCdf1.w, 1.0f);
    EXPECT_FLOAT_EQ(light.selectCdf.x, 1.0f);
}

TEST(BuildGpuScene, ShapeRowsInvertEachOther) {
    const Scene scene = LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
    const GpuSceneData data = BuildGpuScene(scene, 0);
    for (const gpu::GpuShape& s : data.shapes) {
        const glm::vec3 p(0.3f, -1.7f, 2.2f);
        glm::vec3 q, r;
        for (int i = 0; i < 3; ++i)
            q[i] = glm::dot(s.toWorld[i], glm::vec4(p, 1.0f));
        for (int i = 0; i < 3; ++i)
            r[i] = glm::dot(s.toObject[i], glm::vec4(q, 1.0f));
        EXPECT_LT(glm::length(r - p), 1e-4f);
    }
}

TEST(BuildGpuScene, EmittersAreChosenByPower) {
    const std::string text =
        "MATERIAL 0\nRGB 1 1 1\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\nSCATTER 0\n"
        "ABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 1\n\n"
        "MATERIAL 1\nRGB 1 1 1\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\nSCATTER 0\n"
        "ABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 3\n\n"
        "CAMERA\nRES 8 8\nFOVY 30\nITERATIONS 1\nFILE t.png\nframe 0\nEYE 0 0 10\nVIEW 0 0 -1\nUP "
        "0 1 0\n\n"
        "OBJECT 0\ncube\nmaterial 0\nframe 0\nTRANS 0 0 0\nROTAT 0 0 0\nSCALE 1 1 1\n\n"
        "OBJECT 1\ncube\nmaterial 1\nframe 0\nTRANS 3 0 0\nROTAT 0 0 0\nSCALE 1 1 1\n";
    const GpuSceneData data = BuildGpuScene(ParseSceneText(text, "t.txt", "."), 0);
    ASSERT_EQ(data.emitters.size(), 2u);
    EXPECT_NEAR(data.emitters[0].faceCdf1.w, 0.25f, 1e-6f);
    EXPECT_NEAR(data.emitters[1].faceCdf1.w, 0.75f, 1e-6f);
    EXPECT_NEAR(data.emitters[0].selectCdf.x, 0.25f, 1e-6f);
    EXPECT_FLOAT_EQ(data.emitters[1].selectCdf.x, 1.0f);
}

}  // namespace
}  // namespace aperture
