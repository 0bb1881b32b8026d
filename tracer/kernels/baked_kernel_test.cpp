// The baked kernel's scene side: which scenes qualify and the generated constants (the
// megakernel's baked_kernel_render_test.cpp compiles, caches and renders them).
#include "tracer/kernels/baked_kernel.h"

#include <gtest/gtest.h>

#include <string>

#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"

namespace aperture {
namespace {

GpuSceneData SampleScene() {
    return BuildGpuScene(LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt"), 0);
}

// A world-slab test of the baked shape k, as BakedSceneGlsl writes it.
std::string Slab(const std::string& k, const char* tMax) {
    return "IntersectSlabs(" + k + ".worldLo.xyz, " + k + ".worldHi.xyz, o, inv, 0.0, " + tMax +
           ")";
}

// A world-sphere test of the baked shape k, as BakedSceneGlsl writes it.
std::string Sphere(const std::string& k, const char* tMax) {
    return "IntersectWorldSphere(" + k + ".worldLo.xyz, " + k +
           ".worldHi.x, o, d, dd, invDd, 0.0, " + tMax + ")";
}

TEST(BakedKernel, SmallMeshFreeScenesQualify) {
    std::string why;
    EXPECT_TRUE(CanBake(SampleScene(), &why)) << why;
}

TEST(BakedKernel, MeshesAndLargeScenesDoNot) {
    const Scene meshScene = LoadScene(APERTURE_SOURCE_DIR "/scenes/meshes/meshScene.txt");
    std::string why;
    EXPECT_FALSE(CanBake(BuildGpuScene(meshScene, 0), &why));
    EXPECT_NE(why.find("mesh"), std::string::npos) << why;

    GpuSceneData big = SampleScene();
    big.shapes.resize(kMaxBakedShapes + 1, big.shapes[0]);
    EXPECT_FALSE(CanBake(big, &why));
    EXPECT_NE(why.find(std::to_string(kMaxBakedShapes + 1) + " shapes"), std::string::npos) << why;
}

TEST(BakedKernel, GeneratedConstantsCarryEveryShapeExactly) {
    const GpuSceneData scene = SampleScene();
    const std::string glsl = BakedSceneGlsl(scene);
    EXPECT_NE(
        glsl.find("const uint kBakedShapeCount = " + std::to_string(scene.shapes.size()) + "u;"),
        std::string::npos);
    const std::string last = "kBakedShape" + std::to_string(scene.shapes.size() - 1);
    EXPECT_NE(glsl.find("const GpuShape " + last + " = GpuShape("), std::string::npos);
    // The light and the walls are world slabs sharing one reciprocal; spheres keep theirs.
    EXPECT_NE(glsl.find(Slab(last, "tBest")), std::string::npos);
    EXPECT_NE(glsl.find("vec3 inv = SlabReciprocal(d);"), std::string::npos);
    EXPECT_NE(glsl.find(Sphere("kBakedShape5", "tBest")), std::string::npos);
    EXPECT_NE(glsl.find("float invDd = 1.0 / dd;"), std::string::npos);
    // The hit shape's record and its material by index, as selects of the constants (no
    // per-lane load), in scenes of up to kMaxSelectedRecords of each.
    EXPECT_NE(glsl.find("#define APERTURE_BAKED_SHAPE_RECORDS 1"), std::string::npos);
    EXPECT_NE(glsl.find("#define APERTURE_BAKED_MATERIAL_RECORDS 1"), std::string::npos);
    EXPECT_NE(glsl.find("if (i == " + std::to_string(scene.materials.size() - 1) + "u) m = "),
              std::string::npos);
    GpuSceneData many = scene;
    many.shapes.resize(kMaxSelectedRecords + 1, scene.shapes[0]);
    many.materials.resize(kMaxSelectedRecords + 1, scene.materials[0]);
    const std::string manyGlsl = BakedSceneGlsl(many);
    EXPECT_EQ(manyGlsl.find("APERTURE_BAKED_SHAPE_RECORDS"), std::string::npos);
    EXPECT_EQ(manyGlsl.find("APERTURE_BAKED_MATERIAL_RECORDS"), std::string::npos);
    // Nor on a GPU, which reads the record through its cache (BakeChoicesFor).
    const std::string loadsGlsl = BakedSceneGlsl(scene, {.recordSelects = false});
    EXPECT_EQ(loadsGlsl.find("APERTURE_BAKED_SHAPE_RECORDS"), std::string::npos);
    EXPECT_EQ(loadsGlsl.find("APERTURE_BAKED_MATERIAL_RECORDS"), std::string::npos);
    EXPECT_NE(loadsGlsl.find(Slab(last, "tBest")), std::string::npos);
    EXPECT_TRUE(BakeChoicesFor(VK_PHYSICAL_DEVICE_TYPE_CPU).recordSelects);
    EXPECT_FALSE(BakeChoicesFor(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU).recordSelects);
    EXPECT_FALSE(BakeChoicesFor(VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU).recordSelects);
    EXPECT_NE(
        glsl.find("if (i == " + std::to_string(scene.shapes.size() - 1) + "u) s = " + last + ";"),
        std::string::npos);
    // Shadow rays skip the one emitter when it is a cube (OBJECT 8, the last shape), which
    // cannot block a point sampled on its own visible faces; a sphere light can, and stays.
    ASSERT_EQ(scene.emitters.size(), 1u);
    ASSERT_EQ(scene.emitters[0].info.x, scene.shapes.size() - 1);
    EXPECT_EQ(glsl.find(Slab(last, "tMax")), std::string::npos);
    // Slabs, the cheapest test, come first in the shadow test, then spheres.
    const size_t wall = glsl.find(Slab("kBakedShape4", "tMax"));
    const size_t sphere = glsl.find(
        "SegmentMeetsWorldSphere(kBakedShape5.worldLo.xyz, kBakedShape5.worldHi.x, o, d, invDd, "
        "tMax)");
    EXPECT_NE(wall, std::string::npos);
    EXPECT_NE(sphere, std::string::npos);
    EXPECT_LT(wall, sphere);
    GpuSceneData sphereLight = scene;
    sphereLight.emitters[0].info.y = gpu::kShapeSphere;
    sphereLight.shapes.back().info.x = gpu::kShapeSphere;
    EXPECT_NE(BakedSceneGlsl(sphereLight).find("SegmentMeetsWorldSphere(" + last + ".worldLo"),
              std::string::npos);
    // A turned cube (no world bounds) keeps the object-space test, after the spheres.
    GpuSceneData turned = scene;
    turned.shapes[0].worldLo.w = 0.0f;
    const std::string turnedGlsl = BakedSceneGlsl(turned);
    EXPECT_GT(turnedGlsl.find("IntersectShape(kBakedShape0, o, d, 0.0, tMax)"),
              turnedGlsl.find("SegmentMeetsWorldSphere(kBakedShape7."));
    // A value that needs all nine digits survives the text form.
    GpuSceneData odd = scene;
    odd.shapes[0].toWorld[0].x = 0.1f + 1e-8f;
    const std::string oddGlsl = BakedSceneGlsl(odd);
    const size_t shape0 = oddGlsl.find("kBakedShape0 = ");
    const size_t toWorld = oddGlsl.find("vec4[3](", oddGlsl.find("vec4[3](", shape0) + 1);
    ASSERT_NE(toWorld, std::string::npos);
    const size_t at = toWorld + std::string("vec4[3](vec4(").size();
    EXPECT_EQ(std::strtof(oddGlsl.c_str() + at, nullptr), odd.shapes[0].toWorld[0].x)
        << oddGlsl.substr(at, 40);
}

// On GPUs a world box is asked along its thinnest axis before its slab test (SlabAxisMayMeet)
// in shadow rays, not before nearest hits: the sample scene's walls, thin in y (the floor,
// turned about z) and in x (the left wall); on CPU devices, where that only adds work, never.
TEST(BakedKernel, GpusAskWallsAlongTheirThinAxisFirst) {
    const GpuSceneData scene = SampleScene();
    const BakeChoices gpu = BakeChoicesFor(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU);
    EXPECT_TRUE(gpu.slabAxisFirst);
    EXPECT_TRUE(BakeChoicesFor(VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU).slabAxisFirst);
    EXPECT_FALSE(BakeChoicesFor(VK_PHYSICAL_DEVICE_TYPE_CPU).slabAxisFirst);
    const std::string glsl = BakedSceneGlsl(scene, gpu);
    const std::string floor =
        "SlabAxisMayMeet(kBakedShape0.worldLo.y, kBakedShape0.worldHi.y, o.y, inv.y, tMax)";
    const std::string left =
        "SlabAxisMayMeet(kBakedShape3.worldLo.x, kBakedShape3.worldHi.x, o.x, inv.x, tMax)";
    EXPECT_NE(glsl.find(floor), std::string::npos) << floor;
    EXPECT_NE(glsl.find(left), std::string::npos) << left;
    EXPECT_NE(glsl.find("[[branch]] if (SlabAxisMayMeet(kBakedShape0.worldLo.y, "
                        "kBakedShape0.worldHi.y, o.y, inv.y, tMax)) { if (" +
                        Slab("kBakedShape0", "tMax") + " < tMax) return true; }"),
              std::string::npos);
    EXPECT_EQ(glsl.find(", tBest))"), std::string::npos) << "asked before a nearest hit";
    // Spheres keep their own test.
    EXPECT_EQ(glsl.find("SlabAxisMayMeet(kBakedShape5"), std::string::npos);
    EXPECT_EQ(
        BakedSceneGlsl(scene, BakeChoicesFor(VK_PHYSICAL_DEVICE_TYPE_CPU)).find("SlabAxisMayMeet"),
        std::string::npos);
}

TEST(BakedKernel, ASingleEmitterIsBakedWithItsShape) {
    const GpuSceneData scene = SampleScene();  // one light: the cube of OBJECT 8
    ASSERT_EQ(scene.emitters.size(), 1u);
    const std::string glsl = BakedEmittersGlsl(scene);
    EXPECT_NE(glsl.find("#define APERTURE_BAKED_ONE_EMITTER 1"), std::string::npos) << glsl;
    const uint32_t shape = scene.emitters[0].info.x;
    const std::string shapeLiteral = BakedSceneGlsl(scene);
    const size_t at = shapeLiteral.find("kBakedShape" + std::to_string(shape) + " = GpuShape(");
    ASSERT_NE(at, std::string::npos);
    const std::string literal = shapeLiteral.substr(
        at + shapeLiteral.substr(at).find("GpuShape("),
        shapeLiteral.find(";\n", at) - at - shapeLiteral.substr(at).find("GpuShape("));
    EXPECT_NE(glsl.find("const GpuShape kBakedEmitterShape = " + literal + ";"), std::string::npos)
        << glsl;
    EXPECT_NE(glsl.find("const GpuEmitter kBakedEmitter = GpuEmitter(uvec4(" +
                        std::to_string(shape) + "u, "),
              std::string::npos)
        << glsl;
    // Two emitters: the index is computed, so nothing is baked and the buffers are read.
    GpuSceneData two = scene;
    two.emitters.push_back(two.emitters[0]);
    EXPECT_EQ(BakedEmittersGlsl(two).find("APERTURE_BAKED_ONE_EMITTER"), std::string::npos);
}

}  // namespace
}  // namespace aperture
