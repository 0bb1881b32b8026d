// The tracer's emitter sampling (lib/emitters.glsl) through shaders/tests/emitter_eval.comp:
// what SampleEmitter draws must follow the density EmitterAreaPdf reports (the megakernel
// divides NEE by one and weighs MIS with the other), on non-uniformly scaled, rotated
// spheres and cubes, by area and as solid angle from inside; the emitter choice must follow
// the host's power-proportional table.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tracer/model/gpu_scene.h"
#include "tracer/render/test_scenes.h"
#include "tracer/scene/parser.h"
#include "validation/chi2.h"
#include "validation/glsl_harness.h"
#include "validation/tier.h"

namespace aperture::validation {
namespace {

using aperture::testing::CameraBlock;
using aperture::testing::MaterialBlock;
using aperture::testing::ObjectBlock;

constexpr double kPi = std::numbers::pi;
const double kAlpha = SidakAlpha(0.01, 15);  // the chi-square tests of this file

GpuSceneData BuildScene(const std::string& objects) {
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 2) +
                             MaterialBlock(1, "1 0.5 0.5", 0, 0, 0, 7) +
                             CameraBlock(8, 30.0f, "0 0 30", "0 0 -1") + objects;
    return BuildGpuScene(ParseSceneText(text, "emitters.txt", "."), 0);
}

// An ellipsoid and a box, both rotated and scaled unevenly, so the area Jacobian varies.
const char* kEllipsoid = "sphere";
std::string OneShape(const std::string& type) {
    return ObjectBlock(0, type, 0, "0.5 -1 2", "30 45 10", "2 5 1");
}

GlslHarness& Harness() {
    static GlslHarness h(TestKernel::Emitter);
    return h;
}

struct EmitterSamples {
    std::vector<glm::vec4> raw;  // (position, pdfArea), (normal, emitter)
};

// Samples as NEE draws them for a shading point at `from` (a cube: only the faces it sees).
EmitterSamples Sample(const GpuSceneData& scene, uint32_t count, glm::vec3 from,
                      uint32_t lightSampling = gpu::kLightSamplingArea) {
    KernelCall call;
    call.mode = gpu::kModeSampleEmitter;
    call.params[0] = glm::vec4(from, float(lightSampling));
    call.count = count;
    call.outputsPerItem = 2;
    call.selector = uint32_t(scene.emitters.size());
    call.seed = 77;
    call.binding2 = Bytes(scene.shapes);
    call.binding3 = Bytes(scene.emitters);
    return {Harness().Run(call)};
}

// For rays from `origin`: (EmitterAreaPdf at the nearest emitter hit, t, |cos|, emitter) and
// the selection probability, as the megakernel computes them for MIS.
std::vector<glm::vec4> Hits(const GpuSceneData& scene, glm::vec3 origin,
                            const std::vector<glm::vec4>& dirs,
                            uint32_t lightSampling = gpu::kLightSamplingArea) {
    KernelCall call;
    call.mode = gpu::kModeEmitterHit;
    call.count = uint32_t(dirs.size());
    call.outputsPerItem = 2;
    call.selector = uint32_t(scene.emitters.size());
    call.params[0] = glm::vec4(origin, float(lightSampling));
    call.inputs = dirs;
    call.binding2 = Bytes(scene.shapes);
    call.binding3 = Bytes(scene.emitters);
    return Harness().Run(call);
}

struct Affine {
    glm::dmat3 linear;  // object -> world
    glm::dvec3 offset;
    glm::dmat3 inverse;
};
Affine ShapeTransform(const gpu::GpuShape& s) {
    Affine a;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            a.linear[c][r] = s.toWorld[r][c];
        a.offset[r] = s.toWorld[r][3];
    }
    a.inverse = glm::inverse(a.linear);
    return a;
}
// World area per canonical area at object normal n: |det M| |M^-T n| (Nanson), in double.
double Jacobian(const Affine& a, glm::dvec3 n) {
    return std::abs(glm::determinant(a.linear)) * glm::length(glm::transpose(a.inverse) * n);
}

TEST(GlslEmitters, EllipsoidAreaSamplingMatchesEmitterAreaPdf) {
    const GpuSceneData scene = BuildScene(OneShape(kEllipsoid));
    const Affine a = ShapeTransform(scene.shapes[0]);
    const uint32_t count = TierValue(1u << 20, 1u << 22);
    const EmitterSamples s = Sample(scene, count, glm::vec3(0.0f));  // a sphere: any point
    // Bin the canonical unit normal of each sample: a uniform sphere sample maps to it.
    Chi2Grid grid = Chi2Grid::Spherical(101, 51);
    double worst = 0.0;
    for (uint32_t i = 0; i < count; ++i) {
        const glm::dvec3 n = glm::normalize(a.inverse * (glm::dvec3(s.raw[2 * i]) - a.offset));
        grid.AddDirection(n);
        // NEE's density at its own sample against the true one, 1 / (pi J).
        const double truth = 1.0 / (kPi * Jacobian(a, n));
        worst = std::max(worst, std::abs(s.raw[2 * i].w - truth) / truth);
    }
    EXPECT_LT(worst, 1e-4) << "sampled pdfArea differs from 1 / (pi |det M| |M^-T n|)";
    // Expected density over canonical normals: EmitterAreaPdf at the node's surface point
    // (found by a ray from the centre, as a BSDF ray would hit it) times dA_world / dOmega.
    std::vector<glm::vec4> dirs;
    for (const glm::dvec2& p : grid.Nodes())
        dirs.push_back(glm::vec4(glm::vec3(a.linear * FromSpherical(p)), 0.0f));
    const std::vector<glm::vec4> h = Hits(scene, glm::vec3(a.offset), dirs);
    std::vector<double> density;
    for (size_t k = 0; k < dirs.size(); ++k) {
        ASSERT_EQ(h[2 * k].w, 0.0f) << "ray from the centre missed the emitter";
        density.push_back(h[2 * k + 1].x * h[2 * k].x *
                          Jacobian(a, FromSpherical(grid.Nodes()[k])) * 0.25);
    }
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("ellipsoid by area: %s\n", r.Describe().c_str());
}

// Points NEE draws on a box for a shading point at `from` (GPU world), in the domain of its
// faces: uniform by area over the faces `from` sees (all six from inside), none elsewhere,
// and the density the MIS side reports at each point (rays from `from`) must agree.
void ExpectBoxArea(glm::vec3 from, const char* where,
                   uint32_t lightSampling = gpu::kLightSamplingArea) {
    const GpuSceneData scene = BuildScene(OneShape("cube"));
    const Affine a = ShapeTransform(scene.shapes[0]);
    const glm::dvec3 fromObj = a.inverse * (glm::dvec3(from) - a.offset);
    const uint32_t count = TierValue(1u << 20, 1u << 22);
    const EmitterSamples s = Sample(scene, count, from, lightSampling);
    // Domain: x in [0, 6) = face index + first in-face coordinate, y = second coordinate.
    const int perFace = 12;
    Chi2Grid grid({0.0, 0.0}, {6.0, 1.0}, 6 * perFace, perFace);
    auto faceCoords = [](glm::dvec3 p, int* face) {
        const glm::dvec3 q = glm::abs(p);
        const int axis = q.x >= q.y && q.x >= q.z ? 0 : (q.y >= q.z ? 1 : 2);
        *face = 2 * axis + (p[axis] > 0.0 ? 1 : 0);
        return glm::dvec2(p[(axis + 1) % 3] + 0.5, p[(axis + 2) % 3] + 0.5);
    };
    for (uint32_t i = 0; i < count; ++i) {
        int face;
        glm::dvec2 uv = faceCoords(a.inverse * (glm::dvec3(s.raw[2 * i]) - a.offset), &face);
        // The face from the sample's normal (M^T n in object space): a point a solid-angle
        // sampler computes in world space may round past the face's edge.
        int normalFace;
        faceCoords(glm::transpose(a.linear) * glm::dvec3(s.raw[2 * i + 1]), &normalFace);
        if (normalFace != face) {
            const int axis = normalFace / 2;
            glm::dvec3 p = a.inverse * (glm::dvec3(s.raw[2 * i]) - a.offset);
            p[axis] = (normalFace & 1) ? 0.5 : -0.5;
            uv = faceCoords(glm::clamp(p, glm::dvec3(-0.5), glm::dvec3(0.5)), &face);
            face = normalFace;
        }
        grid.Add({face + std::clamp(uv.x, 0.0, 1.0 - 1e-12), std::clamp(uv.y, 0.0, 1.0 - 1e-12)});
    }
    const bool inside = glm::all(glm::lessThanEqual(glm::abs(fromObj), glm::dvec3(0.5)));
    std::vector<glm::vec4> dirs;
    std::vector<double> faceArea;
    std::vector<bool> seen;
    for (const glm::dvec2& p : grid.Nodes()) {
        const int face = std::min(5, int(p.x)), axis = face / 2;
        glm::dvec3 q(0.0);
        q[axis] = (face & 1) ? 0.5 : -0.5;
        // Nodes on a face's edge aim just inside it, so the hit is on that face.
        q[(axis + 1) % 3] = std::clamp((p.x - face) - 0.5, -0.4999, 0.4999);
        q[(axis + 2) % 3] = std::clamp(p.y - 0.5, -0.4999, 0.4999);
        glm::dvec3 n(0.0);
        n[axis] = (face & 1) ? 1.0 : -1.0;
        // Unit directions: the solid-angle side converts its density with t and cos.
        dirs.push_back(
            glm::vec4(glm::vec3(glm::normalize(a.linear * q + a.offset - glm::dvec3(from))), 0.0f));
        faceArea.push_back(Jacobian(a, n));
        seen.push_back(inside || fromObj[axis] * n[axis] > 0.5);
    }
    const std::vector<glm::vec4> h = Hits(scene, from, dirs, lightSampling);
    std::vector<double> density;
    for (size_t k = 0; k < dirs.size(); ++k) {
        density.push_back(seen[k] ? h[2 * k + 1].x * h[2 * k].x * faceArea[k] : 0.0);
    }
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("box %s from %s: %s\n", lightSampling ? "by solid angle" : "by area", where,
                r.Describe().c_str());
}

TEST(GlslEmitters, BoxAreaSamplingMatchesEmitterAreaPdf) {
    const Affine a = ShapeTransform(BuildScene(OneShape("cube")).shapes[0]);
    ExpectBoxArea(glm::vec3(a.offset), "inside");
}

// From outside only the faces the point sees are sampled (here three of the six).
TEST(GlslEmitters, BoxAreaSamplingFromOutsideKeepsToTheVisibleFaces) {
    const GpuSceneData scene = BuildScene(OneShape("cube"));
    ExpectBoxArea(glm::vec3(glm::dvec3(4.0, 1.0, 5.0) - scene.origin), "outside");
}

// Solid-angle density from a point inside the emitter, where each direction meets the
// surface once, or outside a box, where the directions to its visible faces meet them once
// and NEE samples no other face: SampleEmitter's directions against sel * EmitterAreaPdf *
// t^2 / cos, the megakernel's MIS density at a BSDF-sampled hit (0 for directions that miss).
void ExpectSolidAngle(const std::string& type, glm::vec3 pointInFile, bool inside,
                      uint32_t lightSampling = gpu::kLightSamplingArea,
                      const std::string& objects = "") {
    const GpuSceneData scene = BuildScene(objects.empty() ? OneShape(type) : objects);
    // The GPU scene's world is shifted to put the camera at (0, 0, 0), as are its samples.
    const glm::vec3 from(glm::dvec3(pointInFile) - scene.origin);
    const uint32_t count = TierValue(1u << 20, 1u << 22);
    const EmitterSamples s = Sample(scene, count, from, lightSampling);
    // The box's MIS density jumps across its edges; fine nodes keep those cells accurate.
    Chi2Grid grid = Chi2Grid::Spherical(101, 51, type == "cube" ? 15 : 5);
    for (uint32_t i = 0; i < count; ++i)
        grid.AddDirection(glm::dvec3(s.raw[2 * i]) - glm::dvec3(from));
    std::vector<glm::vec4> dirs;
    for (const glm::dvec2& p : grid.Nodes())
        dirs.push_back(glm::vec4(glm::vec3(FromSpherical(p)), 0.0f));
    const std::vector<glm::vec4> h = Hits(scene, from, dirs, lightSampling);
    std::vector<double> density;
    for (size_t k = 0; k < dirs.size(); ++k) {
        const glm::vec4 hit = h[2 * k];
        if (inside)
            ASSERT_EQ(hit.w, 0.0f) << "a direction from inside missed the emitter";
        density.push_back(hit.w < 0.0f ? 0.0
                                       : h[2 * k + 1].x * double(hit.x) * hit.y * hit.y / hit.z);
    }
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("%s %s sampling from %s: %s\n", type.c_str(),
                lightSampling ? "solid-angle" : "area", inside ? "inside" : "outside",
                r.Describe().c_str());
}

// --light-sampling solid-angle (lib/light_sampling.glsl): what NEE draws against the density
// LightHitPdf gives MIS, for a sphere's cone and a rotated, unevenly scaled box's spherical
// rectangles from outside, an ellipsoid's object-space cone, and for the area fall-backs
// (inside a box or an ellipsoid).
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
        const double pdf =
            h[2 * k + 1].x * double(h[2 * k].x) * h[2 * k].y * h[2 * k].y / h[2 * k].z;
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
    const GpuSceneData scene = BuildScene(OneShape("cube"));
    ExpectBoxArea(glm::vec3(glm::dvec3(4.0, 1.0, 5.0) - scene.origin), "outside",
                  gpu::kLightSamplingSolidAngle);
    ExpectBoxArea(glm::vec3(glm::dvec3(1.5, -0.5, 3.0) - scene.origin), "near",
                  gpu::kLightSamplingSolidAngle);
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
    std::vector<double> nee;
    for (uint32_t i = 0; i < n; ++i) {
        const glm::dvec3 toP = glm::dvec3(s.raw[2 * i]) - glm::dvec3(from);
        const double dist = glm::length(toP);
        const double cosLight = std::abs(glm::dot(glm::dvec3(s.raw[2 * i + 1]), toP / dist));
        nee.push_back(s.raw[2 * i].w * dist * dist / cosLight);
        dirs.push_back(glm::vec4(glm::vec3(toP / dist), 0.0f));
    }
    const std::vector<glm::vec4> h = Hits(scene, from, dirs, gpu::kLightSamplingSolidAngle);
    NeeMisGap r;
    for (size_t k = 0; k < dirs.size(); ++k) {
        const double mis =
            h[2 * k + 1].x * double(h[2 * k].x) * h[2 * k].y * h[2 * k].y / h[2 * k].z;
        const double gap = std::abs(mis - nee[k]) / nee[k];
        // A miss, or another face's density (0 for a face it does not see): off the edge. A
        // wrong density on a whole face would put far more rays here than the test allows.
        if (h[2 * k].w < 0.0f || gap > 0.5) {
            r.offEdge += 1.0 / n;
            continue;
        }
        r.worst = std::max(r.worst, gap);
    }
    return r;
}

// Faces under kMinRectangleSolidAngle (1e-3 sr) are sampled by area on the face, still chosen
// by their projected solid angle, and MIS must take the same branch for the same face and
// point: from the first point one visible face is above that solid angle and two below, from
// the second all three are below. What NEE draws against the MIS density over the faces, and
// NEE's own density at its samples against MIS's in the same directions.
TEST(GlslLightSampling, BoxSmallFacesFallBackToAreaAndMatchMisDensity) {
    const GpuSceneData scene = BuildScene(OneShape("cube"));
    const Affine a = ShapeTransform(scene.shapes[0]);
    int large = 0;
    for (const glm::dvec3& file : {glm::dvec3(40.0, 1.0, 50.0), glm::dvec3(3.0, 60.0, 4.0)}) {
        const glm::dvec3 from = file - scene.origin, fromObj = a.inverse * (from - a.offset);
        int small = 0;
        for (int f = 0; f < 6; ++f) {
            if (fromObj[f / 2] * ((f & 1) ? 1.0 : -1.0) <= 0.5)
                continue;  // a face it does not see
            (FaceSolidAngle(a, f, from) < 1e-3 ? small : large) += 1;
        }
        EXPECT_GT(small, 0) << "no face below 1e-3 sr: the area branch is not tested";
        ExpectBoxArea(glm::vec3(from), "afar, small faces", gpu::kLightSamplingSolidAngle);
        const NeeMisGap gap = WorstNeeMisGap(scene, glm::vec3(from), 4096);
        EXPECT_LT(gap.worst, 1e-3) << "NEE's density differs from MIS's";
        EXPECT_LT(gap.offEdge, 2e-3) << "too many sampled directions miss their face";
        std::printf("NEE density within %.1e of MIS's (%.2f%% of the rays off the face's edge)\n",
                    gap.worst, 100.0 * gap.offEdge);
    }
    EXPECT_GT(large, 0) << "no face above 1e-3 sr: the rectangle branch is not tested";
}

TEST(GlslLightSampling, InsideBoxFallsBackToAreaAndMatchesMisDensity) {
    ExpectSolidAngle("cube", {0.6f, -0.2f, 2.0f}, true, gpu::kLightSamplingSolidAngle);
}

TEST(GlslLightSampling, EllipsoidFallsBackToAreaAndMatchesMisDensity) {
    ExpectSolidAngle("sphere", {0.9f, -0.3f, 2.1f}, true, gpu::kLightSamplingSolidAngle);
}

// From outside, every cone or rectangle sample faces the point: the MIS density over all
// directions integrates to 1 (area sampling of a sphere wastes the far half).
TEST(GlslLightSampling, SolidAngleDensityIntegratesToOne) {
    for (const std::string& objects : {kRoundSphere, OneShape("cube")}) {
        const GpuSceneData scene = BuildScene(objects);
        const glm::vec3 x(4.0f, 1.0f, 5.0f);
        const EmitterSamples s = Sample(scene, 1u << 16, x, gpu::kLightSamplingSolidAngle);
        for (uint32_t i = 0; i < (1u << 16); ++i) {
            ASSERT_GE(glm::dot(glm::vec3(s.raw[2 * i + 1]), x - glm::vec3(s.raw[2 * i])), 0.0f)
                << "a back-facing sample";
        }
        std::vector<glm::vec4> dirs;
        const int nPhi = 1024, nCos = 1024;
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int j = 0; j < nCos; ++j)
            for (int i = 0; i < nPhi; ++i)
                dirs.push_back(
                    glm::vec4(glm::vec3(FromSpherical({-kPi + 2 * kPi * (i + u(rng)) / nPhi,
                                                       -1.0 + 2.0 * (j + u(rng)) / nCos})),
                              0));
        const std::vector<glm::vec4> h = Hits(scene, x, dirs, gpu::kLightSamplingSolidAngle);
        double sum = 0.0, sumSq = 0.0;
        for (size_t k = 0; k < dirs.size(); ++k) {
            const glm::vec4 hit = h[2 * k];
            const double f =
                hit.w < 0.0f ? 0.0 : 4.0 * kPi * h[2 * k + 1].x * hit.x * hit.y * hit.y / hit.z;
            sum += f;
            sumSq += f * f;
        }
        const double n = double(dirs.size()), integral = sum / n;
        const double se = std::sqrt((sumSq / n - integral * integral) / n);
        EXPECT_NEAR(integral, 1.0, 4.0 * se + 1e-4) << objects;
        std::printf("solid-angle density from outside: integral %.5f (se %.1e)\n", integral, se);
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
        density.push_back(h[2 * k + 1].x * double(h[2 * k].x) * h[2 * k].y * h[2 * k].y /
                          h[2 * k].z * perSquare[k]);
    }
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(kAlpha)) << what << ": " << r.Describe();
    std::printf("ellipsoid cone %s (object solid angle %.4f sr): %s; NEE pdfArea within %.1e\n",
                what, cone.omega, r.Describe().c_str(), worstPdf);
}

TEST(GlslLightSampling, EllipsoidConeFollowsMisDensity) {
    ExpectEllipsoidCone(kEllipsoidFar, "from afar");
    ExpectEllipsoidCone(kEllipsoidNear, "from 1.3 radii");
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
            const double mis =
                h[2 * k + 1].x * double(h[2 * k].x) * h[2 * k].y * h[2 * k].y / h[2 * k].z;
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
        const std::vector<glm::vec4> h =
            Hits(scene, cone.from, dirs, gpu::kLightSamplingSolidAngle);
        double sum = 0.0, sumSq = 0.0;
        for (size_t k = 0; k < dirs.size(); ++k) {
            const glm::vec4 hit = h[2 * k];
            const double f =
                hit.w < 0.0f ? 0.0 : omegaBound * h[2 * k + 1].x * hit.x * hit.y * hit.y / hit.z;
            sum += f;
            sumSq += f * f;
        }
        const double n = double(dirs.size()), integral = sum / n;
        const double se = std::sqrt((sumSq / n - integral * integral) / n);
        EXPECT_NEAR(integral, 1.0, 4.0 * se + 1e-4);
        std::printf(
            "ellipsoid cone density from outside (object solid angle %.4f sr): integral "
            "%.5f (se %.1e)\n",
            cone.omega, integral, se);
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

TEST(GlslEmitters, EllipsoidSolidAngleFromInsideMatchesMisDensity) {
    ExpectSolidAngle("sphere", {0.9f, -0.3f, 2.1f}, true);
}

TEST(GlslEmitters, BoxSolidAngleFromInsideMatchesMisDensity) {
    ExpectSolidAngle("cube", {0.6f, -0.2f, 2.0f}, true);
}

TEST(GlslEmitters, VisibleSolidAngleDensityIntegratesToTheVisibleFraction) {
    // From outside, NEE draws points on a sphere's far side too (their shadow rays are
    // blocked), on a box only on the faces the point sees. The MIS density over directions
    // must integrate to the fraction of front-facing samples (1 for the box).
    for (const std::string type : {"sphere", "cube"}) {
        const GpuSceneData scene = BuildScene(OneShape(type));
        const glm::vec3 x(4.0f, 1.0f, 5.0f);
        const uint32_t count = 1u << 20;
        const EmitterSamples s = Sample(scene, count, x);
        double visible = 0.0;
        for (uint32_t i = 0; i < count; ++i) {
            if (glm::dot(glm::vec3(s.raw[2 * i + 1]), x - glm::vec3(s.raw[2 * i])) > 0.0f)
                visible += 1.0;
        }
        visible /= count;
        // Uniform directions from x (stratified in (phi, cos theta)).
        std::vector<glm::vec4> dirs;
        const int nPhi = 1024, nCos = 1024;
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int j = 0; j < nCos; ++j)
            for (int i = 0; i < nPhi; ++i)
                dirs.push_back(
                    glm::vec4(glm::vec3(FromSpherical({-kPi + 2 * kPi * (i + u(rng)) / nPhi,
                                                       -1.0 + 2.0 * (j + u(rng)) / nCos})),
                              0));
        const std::vector<glm::vec4> h = Hits(scene, x, dirs);
        double sum = 0.0, sumSq = 0.0;
        for (size_t k = 0; k < dirs.size(); ++k) {
            const glm::vec4 hit = h[2 * k];
            const double f =
                hit.w < 0.0f ? 0.0 : 4.0 * kPi * h[2 * k + 1].x * hit.x * hit.y * hit.y / hit.z;
            sum += f;
            sumSq += f * f;
        }
        const double n = double(dirs.size()), integral = sum / n;
        const double se =
            std::sqrt((sumSq / n - integral * integral) / n + visible * (1 - visible) / count);
        EXPECT_NEAR(integral, visible, 4.0 * se + 1e-4) << type;
        std::printf(
            "%s from outside: visible fraction %.5f, integral of MIS density %.5f (se %.1e)\n",
            type.c_str(), visible, integral, se);
    }
}

TEST(GlslEmitters, SelectionFollowsPowerTable) {
    // Three emitters of different size and radiance; the host table is area * luminance.
    const GpuSceneData scene = BuildScene(ObjectBlock(0, "sphere", 0, "0 0 0", "0 0 0", "1 1 1") +
                                          ObjectBlock(1, "cube", 1, "5 0 0", "10 20 30", "2 1 3") +
                                          ObjectBlock(2, "sphere", 1, "-5 0 0", "0 0 0", "3 3 3"));
    ASSERT_EQ(scene.emitters.size(), 3u);
    const double lum0 = 2.0, lum1 = 7.0 * (0.2126 + 0.7152 * 0.5 + 0.0722 * 0.5);
    const double power[3] = {kPi * lum0, 22.0 * lum1, 9.0 * kPi * lum1};
    const double total = power[0] + power[1] + power[2];
    for (int e = 0; e < 3; ++e)
        EXPECT_NEAR(scene.emitters[e].faceCdf1.w, power[e] / total, 2e-5) << e;
    const uint32_t count = 1u << 20;
    const EmitterSamples s = Sample(scene, count, glm::vec3(0.0f));
    std::vector<double> observed(3, 0.0), expected(3);
    for (uint32_t i = 0; i < count; ++i)
        observed[size_t(s.raw[2 * i + 1].w)] += 1.0;
    for (int e = 0; e < 3; ++e)
        expected[e] = count * scene.emitters[e].faceCdf1.w;
    const ChiSquareResult r = PearsonChiSquare(observed, expected);
    EXPECT_GE(r.pValue, kAlpha) << "chi2 " << r.statistic;
    std::printf("emitter selection: chi2 %.2f dof %d p %.4g\n", r.statistic, r.dof, r.pValue);
}

}  // namespace
}  // namespace aperture::validation
