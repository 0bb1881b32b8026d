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
const double kAlpha = SidakAlpha(0.01, 6);  // the chi-square tests of this file

GpuSceneData BuildScene(const std::string& objects) {
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 2) + MaterialBlock(1, "1 0.5 0.5", 0, 0, 0, 7) +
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
EmitterSamples Sample(const GpuSceneData& scene, uint32_t count, glm::vec3 from) {
    KernelCall call;
    call.mode = gpu::kModeSampleEmitter;
    call.params[0] = glm::vec4(from, 0.0f);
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
std::vector<glm::vec4> Hits(const GpuSceneData& scene, glm::vec3 origin, const std::vector<glm::vec4>& dirs) {
    KernelCall call;
    call.mode = gpu::kModeEmitterHit;
    call.count = uint32_t(dirs.size());
    call.outputsPerItem = 2;
    call.selector = uint32_t(scene.emitters.size());
    call.params[0] = glm::vec4(origin, 0.0f);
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
        for (int c = 0; c < 3; ++c) a.linear[c][r] = s.toWorld[r][c];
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
    for (const glm::dvec2& p : grid.Nodes()) dirs.push_back(glm::vec4(glm::vec3(a.linear * FromSpherical(p)), 0.0f));
    const std::vector<glm::vec4> h = Hits(scene, glm::vec3(a.offset), dirs);
    std::vector<double> density;
    for (size_t k = 0; k < dirs.size(); ++k) {
        ASSERT_EQ(h[2 * k].w, 0.0f) << "ray from the centre missed the emitter";
        density.push_back(h[2 * k + 1].x * h[2 * k].x * Jacobian(a, FromSpherical(grid.Nodes()[k])) * 0.25);
    }
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("ellipsoid by area: %s\n", r.Describe().c_str());
}

// Points NEE draws on a box for a shading point at `from` (GPU world), in the domain of its
// faces: uniform by area over the faces `from` sees (all six from inside), none elsewhere,
// and the density the MIS side reports at each point (rays from `from`) must agree.
void ExpectBoxArea(glm::vec3 from, const char* where) {
    const GpuSceneData scene = BuildScene(OneShape("cube"));
    const Affine a = ShapeTransform(scene.shapes[0]);
    const glm::dvec3 fromObj = a.inverse * (glm::dvec3(from) - a.offset);
    const uint32_t count = TierValue(1u << 20, 1u << 22);
    const EmitterSamples s = Sample(scene, count, from);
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
        const glm::dvec2 uv = faceCoords(a.inverse * (glm::dvec3(s.raw[2 * i]) - a.offset), &face);
        grid.Add({face + std::clamp(uv.x, 0.0, 1.0 - 1e-12), uv.y});
    }
    const bool inside = glm::all(glm::lessThanEqual(glm::abs(fromObj), glm::dvec3(0.5)));
    std::vector<glm::vec4> dirs;
    std::vector<double> faceArea;
    std::vector<bool> seen;
    for (const glm::dvec2& p : grid.Nodes()) {
        const int face = std::min(5, int(p.x)), axis = face / 2;
        glm::dvec3 q(0.0);
        q[axis] = (face & 1) ? 0.5 : -0.5;
        q[(axis + 1) % 3] = (p.x - face) - 0.5;
        q[(axis + 2) % 3] = p.y - 0.5;
        glm::dvec3 n(0.0);
        n[axis] = (face & 1) ? 1.0 : -1.0;
        dirs.push_back(glm::vec4(glm::vec3(a.linear * q + a.offset - glm::dvec3(from)), 0.0f));
        faceArea.push_back(Jacobian(a, n));
        seen.push_back(inside || fromObj[axis] * n[axis] > 0.5);
    }
    const std::vector<glm::vec4> h = Hits(scene, from, dirs);
    std::vector<double> density;
    for (size_t k = 0; k < dirs.size(); ++k) {
        density.push_back(seen[k] ? h[2 * k + 1].x * h[2 * k].x * faceArea[k] : 0.0);
    }
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("box by area from %s: %s\n", where, r.Describe().c_str());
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
void ExpectSolidAngle(const std::string& type, glm::vec3 pointInFile, bool inside) {
    const GpuSceneData scene = BuildScene(OneShape(type));
    // The GPU scene's world is shifted to put the camera at (0, 0, 0), as are its samples.
    const glm::vec3 from(glm::dvec3(pointInFile) - scene.origin);
    const uint32_t count = TierValue(1u << 20, 1u << 22);
    const EmitterSamples s = Sample(scene, count, from);
    // The box's MIS density jumps across its edges; fine nodes keep those cells accurate.
    Chi2Grid grid = Chi2Grid::Spherical(101, 51, type == "cube" ? 15 : 5);
    for (uint32_t i = 0; i < count; ++i) grid.AddDirection(glm::dvec3(s.raw[2 * i]) - glm::dvec3(from));
    std::vector<glm::vec4> dirs;
    for (const glm::dvec2& p : grid.Nodes()) dirs.push_back(glm::vec4(glm::vec3(FromSpherical(p)), 0.0f));
    const std::vector<glm::vec4> h = Hits(scene, from, dirs);
    std::vector<double> density;
    for (size_t k = 0; k < dirs.size(); ++k) {
        const glm::vec4 hit = h[2 * k];
        if (inside) ASSERT_EQ(hit.w, 0.0f) << "a direction from inside missed the emitter";
        density.push_back(hit.w < 0.0f ? 0.0 : h[2 * k + 1].x * double(hit.x) * hit.y * hit.y / hit.z);
    }
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("%s solid angle from %s: %s\n", type.c_str(), inside ? "inside" : "outside",
                r.Describe().c_str());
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
            if (glm::dot(glm::vec3(s.raw[2 * i + 1]), x - glm::vec3(s.raw[2 * i])) > 0.0f) visible += 1.0;
        }
        visible /= count;
        // Uniform directions from x (stratified in (phi, cos theta)).
        std::vector<glm::vec4> dirs;
        const int nPhi = 1024, nCos = 1024;
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int j = 0; j < nCos; ++j)
            for (int i = 0; i < nPhi; ++i)
                dirs.push_back(glm::vec4(glm::vec3(FromSpherical({-kPi + 2 * kPi * (i + u(rng)) / nPhi, -1.0 + 2.0 * (j + u(rng)) / nCos})), 0));
        const std::vector<glm::vec4> h = Hits(scene, x, dirs);
        double sum = 0.0, sumSq = 0.0;
        for (size_t k = 0; k < dirs.size(); ++k) {
            const glm::vec4 hit = h[2 * k];
            const double f = hit.w < 0.0f ? 0.0 : 4.0 * kPi * h[2 * k + 1].x * hit.x * hit.y * hit.y / hit.z;
            sum += f;
            sumSq += f * f;
        }
        const double n = double(dirs.size()), integral = sum / n;
        const double se = std::sqrt((sumSq / n - integral * integral) / n + visible * (1 - visible) / count);
        EXPECT_NEAR(integral, visible, 4.0 * se + 1e-4) << type;
        std::printf("%s from outside: visible fraction %.5f, integral of MIS density %.5f (se %.1e)\n",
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
    for (int e = 0; e < 3; ++e) EXPECT_NEAR(scene.emitters[e].faceCdf1.w, power[e] / total, 2e-5) << e;
    const uint32_t count = 1u << 20;
    const EmitterSamples s = Sample(scene, count, glm::vec3(0.0f));
    std::vector<double> observed(3, 0.0), expected(3);
    for (uint32_t i = 0; i < count; ++i) observed[size_t(s.raw[2 * i + 1].w)] += 1.0;
    for (int e = 0; e < 3; ++e) expected[e] = count * scene.emitters[e].faceCdf1.w;
    const ChiSquareResult r = PearsonChiSquare(observed, expected);
    EXPECT_GE(r.pValue, kAlpha) << "chi2 " << r.statistic;
    std::printf("emitter selection: chi2 %.2f dof %d p %.4g\n", r.statistic, r.dof, r.pValue);
}

}  // namespace
}  // namespace aperture::validation
