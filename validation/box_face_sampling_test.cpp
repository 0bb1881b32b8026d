// --light-sampling solid-angle for box emitters (lib/box_faces.glsl) through
// shaders/tests/emitter_eval.comp: each visible face's spherical rectangle against the density
// LightHitPdf gives MIS, the small faces' area fall-back, the rectangle's solid angle in float,
// the density MIS reuses and the area fall-back inside the box; on a rotated, unevenly scaled
// box (object faces) and on an axis-aligned one (world faces).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tracer/model/gpu_scene.h"
#include "tracer/testing/test_scenes.h"
#include "validation/chi2.h"
#include "validation/emitter_test_util.h"
#include "validation/glsl_harness.h"
#include "validation/tier.h"

namespace aperture::validation {
namespace {

using namespace emitter_testing;
using aperture::testing::ObjectBlock;

// The boxes the rectangle tests run on: one of each kind, and a check that the world box is one.
std::vector<std::string> Boxes() {
    EXPECT_EQ(BuildScene(WorldBox()).shapes[0].worldLo.w, 1.0f)
        << "the world box is not a world slab";
    EXPECT_EQ(BuildScene(OneShape("cube")).shapes[0].worldLo.w, 0.0f);
    return {OneShape("cube"), WorldBox()};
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
    for (const std::string& objects : {OneShape("cube"), WorldBox(), boxAndSphere}) {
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
            if (TestContext().Info().type == VK_PHYSICAL_DEVICE_TYPE_CPU) {
                EXPECT_EQ(differ, 0) << "from " << file.x << " " << file.y << " " << file.z;
            }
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
    ExpectSolidAngle("cube", {0.6f, -0.2f, 2.0f}, true, gpu::kLightSamplingSolidAngle, WorldBox());
}

}  // namespace
}  // namespace aperture::validation
