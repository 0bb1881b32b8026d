#include "validation/emitter_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"
#include "validation/chi2.h"
#include "validation/statistics.h"
#include "validation/tier.h"

namespace aperture::validation::emitter_testing {

using aperture::testing::CameraBlock;
using aperture::testing::MaterialBlock;
using aperture::testing::ObjectBlock;

double Alpha() {
    return SidakAlpha(0.01, 15);
}

GpuSceneData BuildScene(const std::string& objects) {
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 2) +
                             MaterialBlock(1, "1 0.5 0.5", 0, 0, 0, 7) +
                             CameraBlock(8, 30.0f, "0 0 30", "0 0 -1") + objects;
    return BuildGpuScene(ParseSceneText(text, "emitters.txt", "."), 0);
}

std::string OneShape(const std::string& type) {
    return ObjectBlock(0, type, 0, "0.5 -1 2", "30 45 10", "2 5 1");
}

std::string WorldBox() {
    return ObjectBlock(0, "cube", 0, "0.5 -1 2", "0 90 0", "2 5 1");
}

GlslHarness& Harness() {
    static GlslHarness h(TestKernel::Emitter);
    return h;
}

EmitterSamples Sample(const GpuSceneData& scene, uint32_t count, glm::vec3 from,
                      uint32_t lightSampling) {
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

std::vector<glm::vec4> Hits(const GpuSceneData& scene, glm::vec3 origin,
                            const std::vector<glm::vec4>& dirs, uint32_t lightSampling) {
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
double Jacobian(const Affine& a, glm::dvec3 n) {
    return std::abs(glm::determinant(a.linear)) * glm::length(glm::transpose(a.inverse) * n);
}

void ExpectBoxArea(glm::vec3 from, const char* where, uint32_t lightSampling,
                   const std::string& objects) {
    const GpuSceneData scene = BuildScene(objects.empty() ? OneShape("cube") : objects);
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
    EXPECT_TRUE(r.Passed(Alpha())) << r.Describe();
    std::printf("box %s from %s: %s\n", lightSampling ? "by solid angle" : "by area", where,
                r.Describe().c_str());
}

void ExpectSolidAngle(const std::string& type, glm::vec3 pointInFile, bool inside,
                      uint32_t lightSampling, const std::string& objects) {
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
        if (inside) {
            ASSERT_EQ(hit.w, 0.0f) << "a direction from inside missed the emitter";
        }
        density.push_back(MisDensity(h, k));
    }
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(Alpha())) << r.Describe();
    const char* how = lightSampling == gpu::kLightSamplingArea         ? "area"
                      : lightSampling == gpu::kLightSamplingSolidAngle ? "solid-angle"
                                                                       : "mixed";
    std::printf("%s %s sampling from %s: %s\n", type.c_str(), how, inside ? "inside" : "outside",
                r.Describe().c_str());
}

double MisDensity(const std::vector<glm::vec4>& hits, size_t k) {
    const glm::vec4 hit = hits[2 * k];
    return hit.w < 0.0f ? 0.0 : double(hits[2 * k + 1].x) * hit.x * hit.y * hit.y / hit.z;
}

Integral MisDensityIntegral(const GpuSceneData& scene, glm::vec3 from,
                            const std::vector<glm::vec4>& dirs, double solidAngle,
                            uint32_t lightSampling) {
    const std::vector<glm::vec4> h = Hits(scene, from, dirs, lightSampling);
    double sum = 0.0, sumSq = 0.0;
    for (size_t k = 0; k < dirs.size(); ++k) {
        const double f = solidAngle * MisDensity(h, k);
        sum += f;
        sumSq += f * f;
    }
    const double n = double(dirs.size()), mean = sum / n;
    return {.value = mean, .standardError = std::sqrt((sumSq / n - mean * mean) / n)};
}

std::vector<glm::vec4> StratifiedDirections(int nPhi, int nCos, unsigned seed) {
    std::vector<glm::vec4> dirs;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int j = 0; j < nCos; ++j) {
        for (int i = 0; i < nPhi; ++i) {
            // Braces: phi's number is drawn before cos theta's, as the tests always drew them.
            const glm::dvec2 p{-kPi + 2 * kPi * (i + u(rng)) / nPhi,
                               -1.0 + 2.0 * (j + u(rng)) / nCos};
            dirs.push_back(glm::vec4(glm::vec3(FromSpherical(p)), 0.0f));
        }
    }
    return dirs;
}

}  // namespace aperture::validation::emitter_testing
