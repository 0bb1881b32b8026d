// Meshes through the whole path tracer on the default device. Furnaces have exact answers:
// inside a closed emitter of radiance 1 (here a triangle mesh, so next-event estimation picks
// triangles by world area and MIS must recompute that density at BSDF hits), a diffuse
// object reflects exactly its albedo; glass, here a mesh, conserves energy.
#include <gtest/gtest.h>

#include <cmath>

#include "tracer/render/film.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/testing/mesh_test_util.h"
#include "tracer/testing/test_scenes.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;

struct Mean {
    double value = 0.0;
    double standardError = 0.0;
    uint64_t nonFinite = 0;
};

Mean RenderMean(const std::string& text, int res, int64_t spp, uint32_t maxDepth, int frame = 0,
                uint32_t integrator = gpu::kIntegratorPath, uint32_t seed = 1) {
    const Scene scene = testing::ParseMeshScene(text);
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, frame));
    RenderSettings s{.width = res,
                     .height = res,
                     .spp = spp,
                     .seed = seed,
                     .maxDepth = maxDepth,
                     .integrator = integrator};
    RenderStats stats;
    const FilmSums film =
        tracer.Render(s, ComputeCameraBasis(scene.camera, frame, res, res), {}, nullptr, &stats);
    const ImageRGB m = FilmMean(film), v = FilmVarianceOfMean(film);
    Mean r;
    for (size_t i = 0; i < m.rgb.size(); ++i) {
        r.value += m.rgb[i];
        r.standardError += v.rgb[i];
    }
    r.value /= double(m.rgb.size());
    r.standardError = std::sqrt(r.standardError) / double(m.rgb.size());
    r.nonFinite = stats.nonFiniteSamples;
    return r;
}

// A bumpy, jittered closed mesh of radiance 1 (triangles of very different world areas under
// a non-uniform scale) around object 1.
std::string MeshFurnace(const std::string& objectMaterial, const std::string& object) {
    const std::string lamp = testing::WriteBumpySphereObj(
        "furnace.obj", {.rings = 12, .segments = 24, .bump = 0.2f, .jitter = 0.3f, .seed = 9});
    return MaterialBlock(0, "1 1 1", 0, 0, 0, 1) + objectMaterial +
           CameraBlock(8, 5.0f, "0 0 3", "0 0 -1") +
           ObjectBlock(0, lamp, 0, "0 0.5 0", "20 30 10", "14 25 20") +
           ObjectBlock(1, object, 1, "0 0 0", "10 20 0", "2 2 2");
}

void ExpectValue(const Mean& m, double expected) {
    EXPECT_EQ(m.nonFinite, 0u);
    EXPECT_NEAR(m.value, expected, 4.0 * m.standardError + 1e-4)
        << "standard error " << m.standardError;
}

TEST(MeshRender, DiffuseSphereInsideAnEmissiveMeshReflectsItsAlbedo) {
    const std::string text = MeshFurnace(MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0), "sphere");
    ExpectValue(RenderMean(text, 8, 256, 1), 0.5);
    ExpectValue(RenderMean(text, 8, 128, 8), 0.5);
}

TEST(MeshRender, DiffuseSphereInsideAnEmissiveMeshWithTheDirectIntegrator) {
    // Light sampling alone (full weight on the triangle CDF's density).
    ExpectValue(RenderMean(MeshFurnace(MaterialBlock(1, "0.8 0.8 0.8", 0, 0, 0, 0), "sphere"), 8,
                           256, 8, 0, gpu::kIntegratorDirect),
                0.8);
}

TEST(MeshRender, DiffuseMeshInsideAnEmissiveMeshReflectsItsAlbedo) {
    // A convex mesh object (the cube OBJ): geometric normals of flat triangles.
    const std::string cube = testing::WriteCubeObj("diffuse_cube.obj");
    ExpectValue(
        RenderMean(MeshFurnace(MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 0), cube), 8, 256, 1), 0.5);
}

TEST(MeshRender, GlassMeshCubeConservesEnergyInAFurnace) {
    const std::string cube = testing::WriteCubeObj("glass_cube.obj");
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 1) +
                             MaterialBlock(1, "0 0 0", 0, 1, 1.5f, 0) +
                             CameraBlock(8, 5.0f, "0 0 3", "0 0 -1") +
                             ObjectBlock(0, "sphere", 0, "0 0.5 0", "0 0 0", "20 20 20") +
                             ObjectBlock(1, cube, 1, "0 0 0", "30 40 0", "1.5 1.5 1.5");
    // 2048 spp: at 512 this seed's estimate sat 4.2 standard errors high, while 3 seeds at
    // 8192 spp gave 1.00015, 0.99956, 0.99965 (standard error 0.00022): chance, not bias.
    ExpectValue(RenderMean(text, 8, 2048, 64), 1.0);
}

TEST(MeshRender, GlassMeshInsideAnEmissiveMeshConservesEnergy) {
    const std::string gem = testing::WriteBumpySphereObj(
        "gem.obj", {.rings = 10, .segments = 20, .bump = 0.15f, .jitter = 0.2f});
    ExpectValue(RenderMean(MeshFurnace(MaterialBlock(1, "0 0 0", 0, 1, 1.5f, 0), gem), 8, 512, 64),
                1.0);
}

TEST(MeshRender, KeyframesMoveMeshesAsTheyMoveCubes) {
    // The same scene with the object as the analytic cube and as the cube OBJ: frame 1 (moved
    // into view, rotated, scaled) must look the same either way; in frame 0 it is out of view.
    const std::string cube = testing::WriteCubeObj("moving_cube.obj");
    const auto scene = [&](const std::string& type) {
        return MaterialBlock(0, "0.7 0.6 0.5", 0, 0, 0, 0) + MaterialBlock(1, "1 1 1", 0, 0, 0, 4) +
               "CAMERA\nRES 16 16\nFOVY 15\nITERATIONS 4\nFILE t.png\nframe 0\nEYE 0 0 8\nVIEW 0 0 "
               "-1\nUP 0 1 0\n"
               "frame 1\nEYE 0 0 8\nVIEW 0 0 -1\nUP 0 1 0\n\n" +
               "OBJECT 0\n" + type +
               "\nmaterial 0\nframe 0\nTRANS -30 0 0\nROTAT 0 0 0\nSCALE 1 1 1\n"
               "frame 1\nTRANS 1 0.5 0\nROTAT 30 40 10\nSCALE 2 1 1.5\n\n" +
               ObjectBlock(1, "cube", 1, "0 4 0", "0 0 0", "3 0.2 3");
    };
    const Mean analytic = RenderMean(scene("cube"), 16, 64, 2, 1, gpu::kIntegratorPath, 3);
    const Mean mesh = RenderMean(scene(cube), 16, 64, 2, 1, gpu::kIntegratorPath, 3);
    const Mean mesh0 = RenderMean(scene(cube), 16, 64, 2, 0, gpu::kIntegratorPath, 3);
    EXPECT_NEAR(mesh.value, analytic.value,
                4.0 * std::hypot(mesh.standardError, analytic.standardError));
    EXPECT_GT(std::abs(mesh.value - mesh0.value),
              10.0 * std::hypot(mesh.standardError, mesh0.standardError));
}

}  // namespace
}  // namespace aperture
