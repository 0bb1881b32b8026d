#include "tracer/model/material.h"

#include <gtest/gtest.h>

namespace aperture {
namespace {

TEST(ResolveMaterial, DiffuseOnlyKeepsAlbedoAndHasNoPhong) {
    Material m;
    m.rgb = {0.63f, 0.06f, 0.04f};
    m.specRgb = {1, 1, 1};
    const gpu::GpuMaterial g = ResolveMaterial(m);
    EXPECT_EQ(glm::vec3(g.diffuse), m.rgb);
    EXPECT_EQ(g.phong.a, 0.0f);  // SPECEX 0: SPECRGB tints only the mirror
    EXPECT_EQ(g.lobe.x, 0.0f);
    EXPECT_EQ(g.diffuse.a, 0.0f);   // P(mirror)
    EXPECT_EQ(g.specular.a, 0.0f);  // P(mirror) + P(dielectric)
}

TEST(ResolveMaterial, ProbabilitiesAccumulate) {
    Material m;
    m.refl = 0.2f;
    m.refr = 0.5f;
    m.ior = 1.5f;
    const gpu::GpuMaterial g = ResolveMaterial(m);
    EXPECT_FLOAT_EQ(g.diffuse.a, 0.2f);
    EXPECT_FLOAT_EQ(g.specular.a, 0.7f);
    EXPECT_FLOAT_EQ(g.emission.a, 1.5f);
}

TEST(ResolveMaterial, PhongAndDiffuseAreScaledToConserveEnergy) {
    Material m;
    m.rgb = {0.8f, 0.5f, 0.2f};
    m.specRgb = {0.6f, 0.6f, 0.6f};
    m.specExponent = 20.0f;
    const gpu::GpuMaterial g = ResolveMaterial(m);
    // Red sums to 1.4: both lobes shrink by 1/1.4 so the brightest channel sums to exactly 1.
    EXPECT_FLOAT_EQ(g.diffuse.r + g.phong.r, 1.0f);
    EXPECT_FLOAT_EQ(g.diffuse.g, 0.5f / 1.4f);
    EXPECT_FLOAT_EQ(g.phong.a, 20.0f);
    EXPECT_GT(g.lobe.x, 0.0f);
    EXPECT_LT(g.lobe.x, 1.0f);
}

TEST(ResolveMaterial, EmissionIsRgbTimesEmittance) {
    Material m;
    m.rgb = {1.0f, 0.5f, 0.25f};
    m.emittance = 15.0f;
    EXPECT_EQ(glm::vec3(ResolveMaterial(m).emission), glm::vec3(15.0f, 7.5f, 3.75f));
}

}  // namespace
}  // namespace aperture
