// Scene-driven specialization: the features found in a scene (the megakernel's
// kernel_features_render_test.cpp renders the specialized pipeline against the generic one).
#include "tracer/kernels/kernel_features.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;

KernelFeatures Features(const std::string& materials) {
    const std::string text = materials + CameraBlock(8, 45.0f, "0 0 5", "0 0 -1") +
                             ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "1 1 1");
    return FeaturesOf(BuildGpuScene(ParseSceneText(text, "test.txt", "."), 0));
}

TEST(KernelFeatures, DiffuseOnlyNeedsNothing) {
    const KernelFeatures f = Features(MaterialBlock(0, "0.5 0.5 0.5", 0, 0, 0, 0));
    EXPECT_FALSE(f.mirror);
    EXPECT_FALSE(f.dielectric);
    EXPECT_FALSE(f.phong);
    EXPECT_FALSE(f.medium);
    EXPECT_EQ(f.Name(), "lens");  // the lens depends on the camera, decided at render time
}

TEST(KernelFeatures, EachMaterialKindTurnsOnItsCode) {
    EXPECT_TRUE(Features(MaterialBlock(0, "0 0 0", 1, 0, 0, 0)).mirror);
    EXPECT_TRUE(Features(MaterialBlock(0, "0 0 0", 0, 1, 1.5f, 0)).dielectric);
    EXPECT_FALSE(Features(MaterialBlock(0, "0 0 0", 0, 1, 1.5f, 0)).medium);
    EXPECT_TRUE(Features(MaterialBlock(0, "0.5 0.5 0.5", 0, 0, 0, 0, 20.0f)).phong);
}

TEST(KernelFeatures, UnusedMaterialsDoNotCount) {
    // Material 1 is glass, but the only object is made of material 0.
    const KernelFeatures f = Features(MaterialBlock(0, "0.5 0.5 0.5", 0, 0, 0, 0) +
                                      MaterialBlock(1, "0 0 0", 0, 1, 1.5f, 0));
    EXPECT_FALSE(f.dielectric);
}

// Which shapes emit: the light-sampling code of the other kind is compiled out.
TEST(KernelFeatures, EmitterShapesTurnOnTheirSampling) {
    const KernelFeatures none = Features(MaterialBlock(0, "0.5 0.5 0.5", 0, 0, 0, 0));
    EXPECT_FALSE(none.sphereEmitter);
    EXPECT_FALSE(none.cubeEmitter);
    const KernelFeatures sphere = Features(MaterialBlock(0, "1 1 1", 0, 0, 0, 5));
    EXPECT_TRUE(sphere.sphereEmitter);
    EXPECT_FALSE(sphere.cubeEmitter);
    const KernelFeatures box =
        FeaturesOf(BuildGpuScene(LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt"), 0));
    EXPECT_FALSE(box.sphereEmitter);  // its light is the cube OBJECT 8
    EXPECT_TRUE(box.cubeEmitter);
    SpecializationValues values{};
    SetFeatureConstants(box, values);
    EXPECT_EQ(values[gpu::kSpecHasSphereEmitter], 0u);
    EXPECT_EQ(values[gpu::kSpecHasCubeEmitter], 1u);
}

// The sample scene defines a glass with an absorbing medium (material 5) that no object uses.
TEST(KernelFeatures, SampleSceneIsDiffuseOnly) {
    const Scene scene = LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
    const KernelFeatures f = FeaturesOf(BuildGpuScene(scene, 0));
    EXPECT_FALSE(f.mirror);
    EXPECT_FALSE(f.dielectric);
    EXPECT_FALSE(f.phong);
    EXPECT_FALSE(f.medium);
}

// Counters behind barriers only where they pay: not on CPU devices (lavapipe).
TEST(KernelFeatures, WorkgroupCountersOnGpusOnly) {
    EXPECT_FALSE(WorkgroupCountersPay(VK_PHYSICAL_DEVICE_TYPE_CPU));
    EXPECT_TRUE(WorkgroupCountersPay(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU));
    EXPECT_TRUE(WorkgroupCountersPay(VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU));
    EXPECT_TRUE(KernelVariant{}.workgroupCounters);  // the default is the GPUs' choice
}

// MIS reuses the light sample's box-face density only where it pays: not on CPU devices
// (lavapipe: 7% slower with it on the sample scene, docs/notes/sampling-error.md).
TEST(KernelFeatures, LightDensityReuseOnGpusOnly) {
    EXPECT_FALSE(LightDensityReusePays(VK_PHYSICAL_DEVICE_TYPE_CPU));
    EXPECT_TRUE(LightDensityReusePays(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU));
    EXPECT_FALSE(KernelVariant{}.reuseLightDensity);  // the wavefront's: it keeps no density
}

// The default light sampling is the one measured fastest to a given error on each kind of
// device: solid-angle on GPUs (NVIDIA H100), mixed on CPU devices (lavapipe).
TEST(KernelFeatures, DefaultLightSamplingByDevice) {
    EXPECT_EQ(DefaultLightSampling(VK_PHYSICAL_DEVICE_TYPE_CPU), gpu::kLightSamplingMixed);
    EXPECT_EQ(DefaultLightSampling(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU),
              gpu::kLightSamplingSolidAngle);
    EXPECT_EQ(DefaultLightSampling(VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
              gpu::kLightSamplingSolidAngle);
}

}  // namespace
}  // namespace aperture
