// --light-sampling solid-angle (lib/light_sampling.glsl) through shaders/tests/emitter_eval.comp,
// beside the area sampling of emitter_test.cpp (whose helpers, emitter_test_util.h, both use).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "tracer/model/gpu_scene.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"
#include "validation/chi2.h"
#include "validation/emitter_test_util.h"
#include "validation/glsl_harness.h"
#include "validation/tier.h"

namespace aperture::validation {
namespace {

using namespace emitter_testing;
using aperture::testing::CameraBlock;
using aperture::testing::MaterialBlock;
using aperture::testing::ObjectBlock;

const double kAlpha = Alpha();

// --light-sampling solid-angle (lib/light_sampling.glsl): what NEE draws against the density
// LightHitPdf gives MIS, for a sphere's cone, an ellipsoid's object-space cone and the area
// fall-back inside an ellipsoid; --light-sampling mixed; the emitter choice by contribution.
// The boxes' spherical rectangles are box_face_sampling_test.cpp's.
const std::string kRoundSphere = ObjectBlock(0, "sphere", 0, "0.5 -1 2", "30 45 10", "3 3 3");
// A sphere's cone from outside: sampled directions uniform in the cone (chi-square in the
// cone's (phi, (1 - cos theta) / (1 - cos theta_max)) square), every point on the sphere's
// visible cap, and the MIS density in each sampled direction 1 / (2 pi (1 - cos theta_max)).
// (A chi-square over all directions cannot resolve the density's jump at the cone's edge.)
void ExpectCone(glm::dvec3 fromInFile, const char* what) {
    const GpuSceneData scene = BuildScene(kRoundSphere);
    const Affine a = ShapeTransform(scene.shapes[0]);
    const glm::dvec3 c = a.offset, x = fromInFile - scene.origin;
    const double r = 1.5, d = glm::length(c - x);
    const double cosMax = std::sqrt(1.0 - r * r / (d * d)), omega = 2.0 * kPi * (1.0 - cosMax);
    const uint32_t count = TierValue(1u << 20, 1u << 22);
    const EmitterSamples s = Sample(scene, count, glm::vec3(x), gpu::kLightSamplingSolidAngle);
    const glm::dvec3 axis = (c - x) / d;
    const glm::dvec3 t = glm::normalize(
        glm::cross(axis, std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 b = glm::cross(axis, t);
    const int bins = 32;
    std::vector<double> observed(bins * bins, 0.0);
    std::vector<glm::vec4> dirs;
    double worstRadius = 0.0;
    for (uint32_t i = 0; i < count; ++i) {
        const glm::dvec3 p(s.raw[2 * i]);
        worstRadius = std::max(worstRadius, std::abs(glm::length(p - c) - r) / r);
        const glm::dvec3 w = glm::normalize(p - x);
        const double v = std::clamp((1.0 - glm::dot(w, axis)) / (1.0 - cosMax), 0.0, 1.0 - 1e-12);
        const double phi = std::atan2(glm::dot(w, b), glm::dot(w, t)) / (2.0 * kPi) + 0.5;
        observed[size_t(int(v * bins) * bins + std::min(bins - 1, int(phi * bins)))] += 1.0;
        if (i < 4096)
            dirs.push_back(glm::vec4(glm::vec3(w), 0.0f));
    }
    EXPECT_LT(worstRadius, 1e-4) << "a sample off the sphere";
    const std::vector<double> expected(observed.size(), double(count) / (bins * bins));
    const ChiSquareResult chi = PearsonChiSquare(observed, expected);
    EXPECT_GE(chi.pValue, kAlpha) << what << ": chi2 " << chi.statistic;
    const std::vector<glm::vec4> h = Hits(scene, glm::vec3(x), dirs, gpu::kLightSamplingSolidAngle);
    double worstPdf = 0.0;
    for (size_t k = 0; k < dirs.size(); ++k) {
        ASSERT_EQ(h[2 * k].w, 0.0f) << "a sampled direction misses the sphere";
        const double pdf = MisDensity(h, k);
        worstPdf = std::max(worstPdf, std::abs(pdf * omega - 1.0));
    }
    EXPECT_LT(worstPdf, 2e-3) << what << ": MIS density differs from 1 / solid angle";
    std::printf(
        "sphere cone %s (solid angle %.4f sr): chi2 %.1f dof %d p %.3g, MIS density within %.1e\n",
        what, omega, chi.statistic, chi.dof, chi.pValue, worstPdf);
}

TEST(GlslLightSampling, SphereConeIsUniformAndMatchesMisDensity) {
    ExpectCone({4.0, 1.0, 5.0}, "from afar");
}

TEST(GlslLightSampling, NearSphereConeIsUniformAndMatchesMisDensity) {
    ExpectCone({0.5 + 1.8, -1.0, 2.0}, "from 1.2 radii");  // a wide cone
}

TEST(GlslLightSampling, EllipsoidFallsBackToAreaAndMatchesMisDensity) {
    ExpectSolidAngle("sphere", {0.9f, -0.3f, 2.1f}, true, gpu::kLightSamplingSolidAngle);
}

// --light-sampling mixed: spheres by their cone, the other emitters by area, the emitter by
// power. A round sphere, an ellipsoid (its object-space cone) and a box, apart as seen from the
// point, so each sampled direction meets the emitter it was drawn on first. The samplers are
// the ones the tests above check by chi-square (the cones) and emitter_test.cpp (by area);
// here: every sample's own density is what LightHitPdf gives MIS in its direction, and that
// density integrates to 1 over the sphere of directions (the power choice included).
TEST(GlslLightSampling, MixedConesForSpheresAreaForTheRestMatchMisDensity) {
    const GpuSceneData scene =
        BuildScene(ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "2 2 2") +
                   ObjectBlock(1, "sphere", 1, "6 0 0", "30 45 10", "1 3 2") +
                   ObjectBlock(2, "cube", 0, "0 6 0", "30 45 10", "2 1 1.5"));
    const glm::vec3 x(glm::dvec3(2.0, 2.0, 6.0) - scene.origin);
    const uint32_t count = 1u << 14;
    const EmitterSamples s = Sample(scene, count, x, gpu::kLightSamplingMixed);
    std::vector<glm::vec4> dirs;
    std::vector<double> ownDensity;
    std::array<uint32_t, 3> drawn{};
    for (uint32_t i = 0; i < count; ++i) {
        const glm::dvec3 p(s.raw[2 * i]), n(s.raw[2 * i + 1]);
        const glm::dvec3 toLight = p - glm::dvec3(x);
        const double d2 = glm::dot(toLight, toLight);
        const glm::dvec3 w = toLight / std::sqrt(d2);
        ASSERT_LT(glm::dot(n, w), 0.0) << "sample " << i << " faces away from the point";
        ownDensity.push_back(double(s.raw[2 * i].w) * d2 / std::abs(glm::dot(n, w)));
        dirs.push_back(glm::vec4(glm::vec3(w), 0.0f));
        ++drawn.at(size_t(s.raw[2 * i + 1].w));
    }
    for (uint32_t e = 0; e < 3; ++e)
        EXPECT_GT(drawn[e], count / 20) << "emitter " << e;
    const std::vector<glm::vec4> h = Hits(scene, x, dirs, gpu::kLightSamplingMixed);
    double worst = 0.0;
    for (uint32_t i = 0; i < count; ++i) {
        ASSERT_EQ(h[2 * i].w, s.raw[2 * i + 1].w) << "sample " << i << " hits another emitter";
        worst = std::max(worst, std::abs(MisDensity(h, i) / ownDensity[i] - 1.0));
    }
    EXPECT_LT(worst, 2e-3) << "NEE's density and MIS's differ";

    const Integral all = MisDensityIntegral(scene, x, StratifiedDirections(1024, 1024, 7),
                                            4.0 * kPi, gpu::kLightSamplingMixed);
    EXPECT_NEAR(all.value, 1.0, 4.0 * all.standardError + 1e-4);
    std::printf(
        "mixed from outside: drawn %u / %u / %u, NEE vs MIS density within %.1e, "
        "integral %.5f (se %.1e)\n",
        drawn[0], drawn[1], drawn[2], worst, all.value, all.standardError);
}

// Inside a sphere it has no cone: mixed samples it by area, and MIS sees the same density.
TEST(GlslLightSampling, MixedInsideASphereFallsBackToAreaAndMatchesMisDensity) {
    ExpectSolidAngle("sphere", {0.9f, -0.8f, 2.3f}, true, gpu::kLightSamplingMixed, kRoundSphere);
}

// From outside, every cone or rectangle sample faces the point: the MIS density over all
// directions integrates to 1 (area sampling of a sphere wastes the far half).
TEST(GlslLightSampling, SolidAngleDensityIntegratesToOne) {
    for (const std::string& objects : {kRoundSphere, OneShape("cube"), WorldBox()}) {
        const GpuSceneData scene = BuildScene(objects);
        const glm::vec3 x(4.0f, 1.0f, 5.0f);
        const EmitterSamples s = Sample(scene, 1u << 16, x, gpu::kLightSamplingSolidAngle);
        for (uint32_t i = 0; i < (1u << 16); ++i) {
            ASSERT_GE(glm::dot(glm::vec3(s.raw[2 * i + 1]), x - glm::vec3(s.raw[2 * i])), 0.0f)
                << "a back-facing sample";
        }
        const Integral i = MisDensityIntegral(scene, x, StratifiedDirections(1024, 1024, 5),
                                              4.0 * kPi, gpu::kLightSamplingSolidAngle);
        EXPECT_NEAR(i.value, 1.0, 4.0 * i.standardError + 1e-4) << objects;
        std::printf("solid-angle density from outside: integral %.5f (se %.1e)\n", i.value,
                    i.standardError);
    }
}

// An ellipsoid's cone (the rotated, unevenly scaled OneShape("sphere")): the canonical
// sphere's cone seen from the object-space point r, uniform in object directions w, so of
// world density |L w|^3 / (|det L| Omega_r) (Omega_r the object cone's solid angle). Its
// terms in double, from a reference point given in object space.
struct EllipsoidCone {
    Affine a;
    glm::dvec3 r, axis, t, b;  // object-space point, unit axis towards the centre, a frame
    double cosMax, omega, detL;
    glm::vec3 from;  // the reference point in (GPU) world space
    EllipsoidCone(const GpuSceneData& scene, glm::dvec3 rObj)
        : a(ShapeTransform(scene.shapes[0])), r(rObj) {
        const double d = glm::length(r);
        axis = -r / d;
        t = glm::normalize(
            glm::cross(axis, std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
        b = glm::cross(axis, t);
        cosMax = std::sqrt(1.0 - 0.25 / (d * d));
        omega = 2.0 * kPi * (1.0 - cosMax);
        detL = std::abs(glm::determinant(a.linear));
        from = glm::vec3(a.linear * r + a.offset);
    }
    // The object direction of world direction d (any length).
    glm::dvec3 ObjectDirection(glm::dvec3 d) const { return glm::normalize(a.inverse * d); }
    // World density per solid angle of the direction with object direction w.
    double Pdf(glm::dvec3 w) const {
        const double lw = glm::length(a.linear * w);
        return lw * lw * lw / (detL * omega);
    }
    // (1 - cos theta) / (1 - cos theta_max) and phi / (2 pi) + 1/2 of object direction w.
    glm::dvec2 ConeCoords(glm::dvec3 w) const {
        return {(1.0 - glm::dot(w, axis)) / (1.0 - cosMax),
                std::atan2(glm::dot(w, b), glm::dot(w, t)) / (2.0 * kPi) + 0.5};
    }
    glm::dvec3 FromConeCoords(glm::dvec2 c) const {
        const double cosTheta = 1.0 - c.x * (1.0 - cosMax);
        const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
        const double phi = 2.0 * kPi * (c.y - 0.5);
        return cosTheta * axis + sinTheta * (std::cos(phi) * t + std::sin(phi) * b);
    }
};

// Object points from afar (2.7 radii, a narrow cone) and from 1.3 radii
// (a wide one, where |L w| varies most across the cone).
const glm::dvec3 kEllipsoidFar(2.0, 0.9, 1.6), kEllipsoidNear(0.45, -0.3, 0.35);
// The far point's direction, farther: cones of sin^2 theta_max from 7.5e-4 to 8e-3. Where
// sin^2 theta = 1 - cos^2 theta (float) came out above sin^2 theta_max near u = 1, the sample
// was put on the silhouette itself (cos at the light 0, so pdfArea O(1) off); whether it does
// depends on rounding: on lavapipe these four did (0.23 to 5.7 off), on NVIDIA the far point.
glm::dvec3 EllipsoidPointAt(double sin2ThetaMax) {
    return kEllipsoidFar * (0.5 / std::sqrt(sin2ThetaMax) / glm::length(kEllipsoidFar));
}

// What NEE draws against the density MIS reports, in the object cone's square of
// (1 - cos theta) / (1 - cos theta_max) and phi: MIS's world density times the solid angle
// per unit square, (|det L| / |L w|^3) 2 pi (1 - cos theta_max); every sample on the
// ellipsoid, and NEE's own density per area at each sample the double-precision one.
void ExpectEllipsoidCone(glm::dvec3 rObj, const char* what) {
    const GpuSceneData scene = BuildScene(OneShape(kEllipsoid));
    const EllipsoidCone cone(scene, rObj);
    const Affine& a = cone.a;
    const uint32_t count = TierValue(1u << 20, 1u << 22);
    const EmitterSamples s = Sample(scene, count, cone.from, gpu::kLightSamplingSolidAngle);
    Chi2Grid grid({0.0, 0.0}, {1.0, 1.0}, 32, 32);
    double worstRadius = 0.0, worstPdf = 0.0;
    for (uint32_t i = 0; i < count; ++i) {
        const glm::dvec3 p(s.raw[2 * i]), q = a.inverse * (p - a.offset);
        worstRadius = std::max(worstRadius, std::abs(glm::length(q) - 0.5) / 0.5);
        const glm::dvec3 w = glm::normalize(q - cone.r);
        const glm::dvec2 c = cone.ConeCoords(w);
        grid.Add({std::clamp(c.x, 0.0, 1.0 - 1e-12), std::clamp(c.y, 0.0, 1.0 - 1e-12)});
        // Per area at p: the solid-angle density times |cos| / distance^2.
        const glm::dvec3 n = glm::normalize(glm::transpose(a.inverse) * q),
                         toP = p - glm::dvec3(cone.from);
        const double dist = glm::length(toP);
        const double truth = cone.Pdf(w) * std::abs(glm::dot(n, toP)) / (dist * dist * dist);
        worstPdf = std::max(worstPdf, std::abs(s.raw[2 * i].w - truth) / truth);
    }
    EXPECT_LT(worstRadius, 1e-4) << what << ": a sample off the ellipsoid";
    EXPECT_LT(worstPdf, 2e-3) << what << ": NEE's pdfArea differs from |L w|^3 / (|det L| Omega)";
    std::vector<glm::vec4> dirs;
    std::vector<double> perSquare;
    for (const glm::dvec2& c : grid.Nodes()) {
        // Nodes on the cone's edge aim just inside it, where the ray meets the ellipsoid.
        const glm::dvec3 w = cone.FromConeCoords({std::min(c.x, 0.999), c.y});
        dirs.push_back(glm::vec4(glm::vec3(glm::normalize(a.linear * w)), 0.0f));
        const double lw = glm::length(a.linear * w);
        perSquare.push_back(cone.detL / (lw * lw * lw) * cone.omega);
    }
    const std::vector<glm::vec4> h = Hits(scene, cone.from, dirs, gpu::kLightSamplingSolidAngle);
    std::vector<double> density;
    for (size_t k = 0; k < dirs.size(); ++k) {
        ASSERT_EQ(h[2 * k].w, 0.0f) << what << ": a direction in the cone misses the ellipsoid";
        density.push_back(MisDensity(h, k) * perSquare[k]);
    }
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(kAlpha)) << what << ": " << r.Describe();
    std::printf("ellipsoid cone %s (object solid angle %.4f sr): %s; NEE pdfArea within %.1e\n",
                what, cone.omega, r.Describe().c_str(), worstPdf);
}

TEST(GlslLightSampling, EllipsoidConeFollowsMisDensity) {
    ExpectEllipsoidCone(kEllipsoidFar, "from afar");
    ExpectEllipsoidCone(kEllipsoidNear, "from 1.3 radii");
    for (double sin2 : {7.5e-4, 1e-3, 3e-3, 8e-3}) {
        char what[48];
        std::snprintf(what, sizeof what, "with sin^2 theta_max %g", sin2);
        ExpectEllipsoidCone(EllipsoidPointAt(sin2), what);
    }
}

// In each direction NEE sampled, a BSDF ray finds the density NEE used (per solid angle:
// pdfArea t^2 / |cos|), and both are the double-precision one.
TEST(GlslLightSampling, EllipsoidConeMatchesMisDensity) {
    const GpuSceneData scene = BuildScene(OneShape(kEllipsoid));
    for (const glm::dvec3& rObj : {kEllipsoidFar, kEllipsoidNear}) {
        const EllipsoidCone cone(scene, rObj);
        const EmitterSamples s = Sample(scene, 4096, cone.from, gpu::kLightSamplingSolidAngle);
        std::vector<glm::vec4> dirs;
        std::vector<double> neeSolid;
        for (uint32_t i = 0; i < 4096; ++i) {
            const glm::dvec3 toP = glm::dvec3(s.raw[2 * i]) - glm::dvec3(cone.from);
            const double dist = glm::length(toP);
            const double cosLight = std::abs(glm::dot(glm::dvec3(s.raw[2 * i + 1]), toP / dist));
            neeSolid.push_back(s.raw[2 * i].w * dist * dist / cosLight);
            dirs.push_back(glm::vec4(glm::vec3(toP / dist), 0.0f));
        }
        const std::vector<glm::vec4> h =
            Hits(scene, cone.from, dirs, gpu::kLightSamplingSolidAngle);
        double worstNee = 0.0, worstTruth = 0.0;
        for (size_t k = 0; k < dirs.size(); ++k) {
            ASSERT_EQ(h[2 * k].w, 0.0f) << "a sampled direction misses the ellipsoid";
            const double mis = MisDensity(h, k);
            const double truth = cone.Pdf(cone.ObjectDirection(glm::dvec3(dirs[k])));
            worstNee = std::max(worstNee, std::abs(mis - neeSolid[k]) / neeSolid[k]);
            worstTruth = std::max(worstTruth, std::abs(mis - truth) / truth);
        }
        EXPECT_LT(worstNee, 2e-3) << "MIS density differs from NEE's";
        EXPECT_LT(worstTruth, 2e-3) << "MIS density differs from |L w|^3 / (|det L| Omega)";
        std::printf(
            "ellipsoid cone (object solid angle %.4f sr): MIS within %.1e of NEE, %.1e of "
            "the double-precision density\n",
            cone.omega, worstNee, worstTruth);
    }
}

// From outside an ellipsoid the MIS density over world directions integrates to 1: directions
// uniform in the cone of its bounding sphere (radius half its longest axis), which holds it.
TEST(GlslLightSampling, EllipsoidConeDensityIntegratesToOne) {
    const GpuSceneData scene = BuildScene(OneShape(kEllipsoid));
    for (const glm::dvec3& rObj : {kEllipsoidFar, glm::dvec3(0.2, 1.4, 0.0)}) {
        const EllipsoidCone cone(scene, rObj);
        const glm::dvec3 toCentre = cone.a.offset - glm::dvec3(cone.from);
        const double d = glm::length(toCentre), bound = 2.5 * 1.001;
        ASSERT_GT(d, bound) << "the point must be outside the bounding sphere";
        const double cosBound = std::sqrt(1.0 - bound * bound / (d * d));
        const double omegaBound = 2.0 * kPi * (1.0 - cosBound);
        const glm::dvec3 axis = toCentre / d;
        const glm::dvec3 t = glm::normalize(
            glm::cross(axis, std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
        const glm::dvec3 b = glm::cross(axis, t);
        std::vector<glm::vec4> dirs;
        const int n1 = 1024;
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int j = 0; j < n1; ++j)
            for (int i = 0; i < n1; ++i) {
                const double cosTheta = 1.0 - (j + u(rng)) / n1 * (1.0 - cosBound);
                const double sinTheta = std::sqrt(1.0 - cosTheta * cosTheta);
                const double phi = 2.0 * kPi * (i + u(rng)) / n1;
                dirs.push_back(glm::vec4(
                    glm::vec3(cosTheta * axis + sinTheta * (std::cos(phi) * t + std::sin(phi) * b)),
                    0.0f));
            }
        const Integral i =
            MisDensityIntegral(scene, cone.from, dirs, omegaBound, gpu::kLightSamplingSolidAngle);
        EXPECT_NEAR(i.value, 1.0, 4.0 * i.standardError + 1e-4);
        std::printf(
            "ellipsoid cone density from outside (object solid angle %.4f sr): integral "
            "%.5f (se %.1e)\n",
            cone.omega, i.value, i.standardError);
    }
}

TEST(GlslLightSampling, ChoiceFollowsContributionAtThePoint) {
    // A dim near sphere, a bright far box, a bright far sphere: from x the choice must follow
    // the probabilities the MIS side reports, which differ from the power table.
    const GpuSceneData scene = BuildScene(ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "1 1 1") +
                                          ObjectBlock(1, "cube", 1, "5 0 0", "10 20 30", "2 1 3") +
                                          ObjectBlock(2, "sphere", 1, "-5 0 0", "0 0 0", "3 3 3"));
    const glm::vec3 x(glm::dvec3(0.0, 2.0, 0.5) - scene.origin);
    KernelCall call{.mode = gpu::kModeContributionProbability, .count = 3, .selector = 3};
    call.params[0] = glm::vec4(x, float(gpu::kLightSamplingSolidAngle));
    call.binding2 = Bytes(scene.shapes);
    call.binding3 = Bytes(scene.emitters);
    const std::vector<glm::vec4> prob = Harness().Run(call);
    EXPECT_NEAR(prob[0].x + prob[1].x + prob[2].x, 1.0, 1e-5);
    EXPECT_GT(prob[0].x, scene.emitters[0].faceCdf1.w) << "the near emitter should gain";
    const uint32_t count = 1u << 20;
    const EmitterSamples s = Sample(scene, count, x, gpu::kLightSamplingSolidAngle);
    std::vector<double> observed(3, 0.0), expected(3);
    for (uint32_t i = 0; i < count; ++i)
        observed[size_t(s.raw[2 * i + 1].w)] += 1.0;
    for (int e = 0; e < 3; ++e)
        expected[e] = count * prob[e].x;
    const ChiSquareResult r = PearsonChiSquare(observed, expected);
    EXPECT_GE(r.pValue, kAlpha) << "chi2 " << r.statistic;
    std::printf(
        "contribution choice: P = (%.4f, %.4f, %.4f), power table (%.4f, %.4f, %.4f), chi2 %.2f "
        "dof %d p %.4g\n",
        prob[0].x, prob[1].x, prob[2].x, scene.emitters[0].faceCdf1.w, scene.emitters[1].faceCdf1.w,
        scene.emitters[2].faceCdf1.w, r.statistic, r.dof, r.pValue);
}

}  // namespace
}  // namespace aperture::validation
