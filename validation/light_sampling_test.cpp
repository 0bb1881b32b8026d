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
// LightHitPdf gives MIS, for a sphere's cone and a rotated, unevenly scaled box's spherical
// rectangles from outside, an ellipsoid's object-space cone, and for the area fall-backs
// (inside a box or an ellipsoid).
const std::string kRoundSphere = ObjectBlock(0, "sphere", 0, "0.5 -1 2", "30 45 10", "3 3 3");
// OneShape("cube") turned a quarter about y: axis-aligned, so solid-angle sampling takes it by
// its world bounds and world faces (lib/box_faces.glsl), as the sample scene's light.
const std::string kWorldBox = ObjectBlock(0, "cube", 0, "0.5 -1 2", "0 90 0", "2 5 1");

// The boxes the rectangle tests run on: one of each kind, and a check that the world box is one.
std::vector<std::string> Boxes() {
    EXPECT_EQ(BuildScene(kWorldBox).shapes[0].worldLo.w, 1.0f)
        << "the world box is not a world slab";
    EXPECT_EQ(BuildScene(OneShape("cube")).shapes[0].worldLo.w, 0.0f);
    return {OneShape("cube"), kWorldBox};
}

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

// The box's faces from outside, in the domain of its faces (as by area above): the density
// per area that spherical-rectangle sampling produces is the MIS density times cos / t^2.
TEST(GlslLightSampling, BoxSphericalRectanglesMatchMisDensity) {
    for (const std::string& box : Boxes()) {
        const GpuSceneData scene = BuildScene(box);
        ExpectBoxArea(glm::vec3(glm::dvec3(4.0, 1.0, 5.0) - scene.origin), "outside",
                      gpu::kLightSamplingSolidAngle, box);
        ExpectBoxArea(glm::vec3(glm::dvec3(1.5, -0.5, 3.0) - scene.origin), "near",
                      gpu::kLightSamplingSolidAngle, box);
    }
}

// Solid angle of face f of the box (axis f / 2, side f & 1) seen from world point `from`, in
// double: Van Oosterom and Strackee's formula for the face's two triangles.
double FaceSolidAngle(const Affine& a, int f, glm::dvec3 from) {
    const int axis = f / 2;
    glm::dvec3 corner[4];  // in the face's (u, v) order (-, -), (+, -), (+, +), (-, +)
    for (int k = 0; k < 4; ++k) {
        glm::dvec3 q(0.0);
        q[axis] = (f & 1) ? 0.5 : -0.5;
        q[(axis + 1) % 3] = (k == 1 || k == 2) ? 0.5 : -0.5;
        q[(axis + 2) % 3] = k >= 2 ? 0.5 : -0.5;
        corner[k] = a.linear * q + a.offset - from;
    }
    auto triangle = [](glm::dvec3 x, glm::dvec3 y, glm::dvec3 z) {
        const double lx = glm::length(x), ly = glm::length(y), lz = glm::length(z);
        return 2.0 * std::atan2(std::abs(glm::dot(x, glm::cross(y, z))),
                                lx * ly * lz + glm::dot(x, y) * lz + glm::dot(x, z) * ly +
                                    glm::dot(y, z) * lx);
    };
    return triangle(corner[0], corner[1], corner[2]) + triangle(corner[0], corner[2], corner[3]);
}

// NEE's density per solid angle at each of `n` samples from `from` (pdfArea t^2 / |cos|)
// against the MIS density a BSDF ray in the same direction finds: the worst relative gap, and
// the fraction of rays that graze past the sampled face's edge (they miss the box, or meet it
// on another face; float rounding of the far, edge-on faces).
struct NeeMisGap {
    double worst = 0.0, offEdge = 0.0;
};
NeeMisGap WorstNeeMisGap(const GpuSceneData& scene, glm::vec3 from, uint32_t n) {
    const EmitterSamples s = Sample(scene, n, from, gpu::kLightSamplingSolidAngle);
    std::vector<glm::vec4> dirs;
    std::vector<double> nee, neeCos;
    for (uint32_t i = 0; i < n; ++i) {
        const glm::dvec3 toP = glm::dvec3(s.raw[2 * i]) - glm::dvec3(from);
        const double dist = glm::length(toP);
        const double cosLight = std::abs(glm::dot(glm::dvec3(s.raw[2 * i + 1]), toP / dist));
        nee.push_back(s.raw[2 * i].w * dist * dist / cosLight);
        neeCos.push_back(cosLight);
        dirs.push_back(glm::vec4(glm::vec3(toP / dist), 0.0f));
    }
    const std::vector<glm::vec4> h = Hits(scene, from, dirs, gpu::kLightSamplingSolidAngle);
    NeeMisGap r;
    for (size_t k = 0; k < dirs.size(); ++k) {
        const double mis =
            h[2 * k + 1].x * double(h[2 * k].x) * h[2 * k].y * h[2 * k].y / h[2 * k].z;
        const double gap = std::abs(mis - nee[k]) / nee[k];
        // A miss, or another face's density (0 for a face it does not see; near an edge the
        // neighbour's, a few percent off, told apart by its cosine, as the faces are at right
        // angles): off the edge. A wrong density on a whole face would put far more rays here
        // than the test allows.
        const bool otherFace = std::abs(h[2 * k].z - neeCos[k]) > 1e-3 * neeCos[k] + 1e-5;
        if (h[2 * k].w < 0.0f || otherFace || gap > 0.5) {
            r.offEdge += 1.0 / n;
            continue;
        }
        r.worst = std::max(r.worst, gap);
    }
    return r;
}

void ExpectSmallFacesFallBackToArea(const std::string& box, const std::vector<glm::dvec3>& points) {
    const GpuSceneData scene = BuildScene(box);
    const Affine a = ShapeTransform(scene.shapes[0]);
    int large = 0;
    for (const glm::dvec3& file : points) {
        const glm::dvec3 from = file - scene.origin, fromObj = a.inverse * (from - a.offset);
        int small = 0;
        for (int f = 0; f < 6; ++f) {
            if (fromObj[f / 2] * ((f & 1) ? 1.0 : -1.0) <= 0.5)
                continue;  // a face it does not see
            (FaceSolidAngle(a, f, from) < 1e-3 ? small : large) += 1;
        }
        EXPECT_GT(small, 0) << "no face below 1e-3 sr: the area branch is not tested";
        ExpectBoxArea(glm::vec3(from), "afar, small faces", gpu::kLightSamplingSolidAngle, box);
        const NeeMisGap gap = WorstNeeMisGap(scene, glm::vec3(from), 4096);
        EXPECT_LT(gap.worst, 1e-3) << "NEE's density differs from MIS's";
        EXPECT_LT(gap.offEdge, 2e-3) << "too many sampled directions miss their face";
        std::printf("NEE density within %.1e of MIS's (%.2f%% of the rays off the face's edge)\n",
                    gap.worst, 100.0 * gap.offEdge);
    }
    EXPECT_GT(large, 0) << "no face above 1e-3 sr: the rectangle branch is not tested";
}

// Faces under kMinRectangleSolidAngle (1e-3 sr) are sampled by area on the face, still chosen
// by their projected solid angle, and MIS must take the same branch for the same face and
// point: from the first point one visible face is above that solid angle and two below, from
// the second all three are below. What NEE draws against the MIS density over the faces, and
// NEE's own density at its samples against MIS's in the same directions.
TEST(GlslLightSampling, BoxSmallFacesFallBackToAreaAndMatchMisDensity) {
    const std::vector<std::string> boxes = Boxes();
    ExpectSmallFacesFallBackToArea(boxes[0], {{40.0, 1.0, 50.0}, {3.0, 60.0, 4.0}});
    ExpectSmallFacesFallBackToArea(boxes[1],
                                   {{30.0, 40.0, 1.0}, {3.0, 60.0, 4.0}});  // the world box
}

// The spherical rectangle's solid angle in float (four corner angles in one complex product,
// lib/light_sampling.glsl) against the double formula above, from points all around the box,
// near and far, for every face each sees: within 2e-4 relatively wherever the rectangle is
// sampled (at or above kMinRectangleSolidAngle, 1e-3 sr; lavapipe 1.7e-4 at worst); numpy's
// float32 emulation of the same arithmetic is within 4e-5, the acos form it replaced 2e-3.
constexpr double kRectangleSolidAngleTolerance = 2e-4;  // relative, in float on the device

// The face index the shader gives object face f of the box: f itself, or for a world box
// (lib/box_faces.glsl) 2 * world axis + side of the face's world normal.
int ShaderFace(const gpu::GpuShape& shape, const Affine& a, int f) {
    if (shape.worldLo.w == 0.0f)
        return f;
    glm::dvec3 n(0.0);
    n[f / 2] = (f & 1) ? 1.0 : -1.0;
    const glm::dvec3 w = glm::transpose(a.inverse) * n;
    const glm::dvec3 q = glm::abs(w);
    const int axis = q.x >= q.y && q.x >= q.z ? 0 : (q.y >= q.z ? 1 : 2);
    return 2 * axis + (w[axis] > 0.0 ? 1 : 0);
}

void ExpectRectangleSolidAngleInFloat(const std::string& box) {
    const GpuSceneData scene = BuildScene(box);
    const Affine a = ShapeTransform(scene.shapes[0]);
    std::mt19937 rng(5);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> logDistance(std::log(1.2), std::log(200.0));
    const glm::dvec3 centre = a.offset;
    std::vector<glm::vec4> inputs;
    std::vector<double> exact;
    std::uniform_real_distribution<double> onFace(-0.45, 0.45),
        logHeight(std::log(1e-3), std::log(0.5));
    for (int k = 0; inputs.size() < 20000; ++k) {
        glm::dvec3 from;
        if (k % 2 == 0) {  // around the box, 3.6 to 600 from its centre
            const glm::dvec3 dir(normal(rng), normal(rng), normal(rng));
            from = centre + glm::normalize(dir) * 3.0 * std::exp(logDistance(rng));
        } else {  // over one face, 1e-3 to 0.5 (object units) above it: up to nearly 2 pi sr
            glm::dvec3 q(onFace(rng), onFace(rng), onFace(rng));
            const int f = k / 2 % 6;
            q[f / 2] = ((f & 1) ? 1.0 : -1.0) * (0.5 + std::exp(logHeight(rng)));
            from = a.linear * q + a.offset;
        }
        const glm::dvec3 fromObj = a.inverse * (from - a.offset);
        for (int f = 0; f < 6; ++f) {
            if (fromObj[f / 2] * ((f & 1) ? 1.0 : -1.0) <= 0.5)
                continue;  // a face it does not see
            inputs.push_back(glm::vec4(glm::vec3(from), float(ShaderFace(scene.shapes[0], a, f))));
            exact.push_back(FaceSolidAngle(a, f, glm::dvec3(glm::vec3(from))));
        }
    }
    KernelCall call;
    call.mode = gpu::kModeRectangleSolidAngle;
    call.count = uint32_t(inputs.size());
    call.outputsPerItem = 1;
    call.selector = uint32_t(scene.emitters.size());
    call.inputs = inputs;
    call.binding2 = Bytes(scene.shapes);
    call.binding3 = Bytes(scene.emitters);
    const std::vector<glm::vec4> r = Harness().Run(call);
    double worst = 0.0, largest = 0.0;
    int sampled = 0;
    for (size_t k = 0; k < exact.size(); ++k) {
        if (exact[k] < 1e-3)
            continue;
        ++sampled;
        largest = std::max(largest, exact[k]);
        worst = std::max(worst, std::abs(double(r[k].x) - exact[k]) / exact[k]);
    }
    EXPECT_GT(sampled, 5000);
    EXPECT_GT(largest, 3.2) << "no face seen at more than pi sr: the branch past pi is not tested";
    EXPECT_LT(worst, kRectangleSolidAngleTolerance);
    std::printf(
        "%d face rectangles of 1e-3 sr or more (up to %.2f sr): worst relative error %.1e\n",
        sampled, largest, worst);
}

TEST(GlslLightSampling, RectangleSolidAngleIsTheExactOneInFloat) {
    for (const std::string& box : Boxes()) {
        ExpectRectangleSolidAngleInFloat(box);
    }
}

// MIS at a BSDF hit of the box face that NEE sampled from the same point takes NEE's density
// (lib/light_face_density.glsl) instead of building the face's rectangle again. It must be
// what LightHitPdf computes without it, wherever it is taken: to the bit on a CPU device. On a
// GPU the compiler may contract the two sites' arithmetic differently (on the NVIDIA H100 the
// bits differed from two of the six points; by how much was not printed), so there within
// twice the rectangle's float tolerance above: both are that close to the exact density. And it
// must be taken for most samples, else this checks nothing. Points outside, near and afar
// (whose small faces are sampled by area and leave nothing), with one box and with a box and a
// sphere (the emitter chosen by contribution).
TEST(GlslLightSampling, ReusedBoxFaceDensityIsLightHitPdf) {
    const std::string boxAndSphere = ObjectBlock(0, "cube", 0, "0.5 -1 2", "30 45 10", "2 5 1") +
                                     ObjectBlock(1, "sphere", 0, "-4 0 2", "0 0 0", "1 1 1");
    for (const std::string& objects : {OneShape("cube"), kWorldBox, boxAndSphere}) {
        const GpuSceneData scene = BuildScene(objects);
        for (const glm::dvec3& file :
             {glm::dvec3(4.0, 1.0, 5.0), glm::dvec3(1.5, -0.5, 3.0), glm::dvec3(40.0, 1.0, 50.0)}) {
            KernelCall call;
            call.mode = gpu::kModeReusedLightDensity;
            call.params[0] =
                glm::vec4(glm::vec3(file - scene.origin), float(gpu::kLightSamplingSolidAngle));
            call.count = 4096;
            call.outputsPerItem = 1;
            call.selector = uint32_t(scene.emitters.size());
            call.seed = 91;
            call.binding2 = Bytes(scene.shapes);
            call.binding3 = Bytes(scene.emitters);
            const std::vector<glm::vec4> r = Harness().Run(call);
            int taken = 0, differ = 0;
            double worst = 0.0;
            for (const glm::vec4& v : r) {
                if (v.z == 0.0f || v.w < 0.0f)
                    continue;  // nothing left to reuse, or the ray missed
                ++taken;
                differ += v.x != v.y;
                worst = std::max(worst, std::abs(double(v.x) / double(v.y) - 1.0));
            }
            if (TestContext().Info().type == VK_PHYSICAL_DEVICE_TYPE_CPU)
                EXPECT_EQ(differ, 0) << "from " << file.x << " " << file.y << " " << file.z;
            EXPECT_LE(worst, 2.0 * kRectangleSolidAngleTolerance)
                << "from " << file.x << " " << file.y << " " << file.z;
            EXPECT_GT(taken, int(call.count) / 4)
                << "from " << file.x << " " << file.y << " " << file.z;
            std::printf(
                "from (%g, %g, %g), %zu emitters: %d of %u samples left a density, %d differ "
                "(at most %.1e relatively)\n",
                file.x, file.y, file.z, scene.emitters.size(), taken, call.count, differ, worst);
        }
    }
}

TEST(GlslLightSampling, InsideBoxFallsBackToAreaAndMatchesMisDensity) {
    ExpectSolidAngle("cube", {0.6f, -0.2f, 2.0f}, true, gpu::kLightSamplingSolidAngle);
    ExpectSolidAngle("cube", {0.6f, -0.2f, 2.0f}, true, gpu::kLightSamplingSolidAngle, kWorldBox);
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
    for (const std::string& objects : {kRoundSphere, OneShape("cube"), kWorldBox}) {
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
