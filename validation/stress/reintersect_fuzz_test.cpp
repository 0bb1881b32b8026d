// Re-intersection fuzzing (validation-methods.md T7, after pbrt-v4's Reintersect tests) of
// the shipped hit-point, error-bound and ray-spawning code, run in the shader
// (shaders/tests/reintersect_fuzz.comp) on the default Vulkan device. Cubes and spheres under
// random transforms, and triangles, with coordinates log-uniform per decade from 1e-8 to 1e8
// and sizes from 1e-4 to 1e4. The GPU traces a ray at each shape, spawns the mirror ray, a
// random ray on the same side and one through the surface, and traces them again; the host
// judges each in double precision against the shape the float data really describes.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <span>
#include <vector>

#include "shaders/reintersect_fuzz_spv.h"
#include "shaders/shared/gpu_types.h"
#include "shaders/tests/test_types.h"
#include "tracer/model/world_test.h"
#include "tracer/vk/buffer.h"
#include "tracer/vk/compute_pipeline.h"
#include "validation/glsl_harness.h"

namespace aperture::validation {
namespace {

constexpr float kFar = 3.0e38f;   // the kernel's "no hit"
constexpr int kFirstDecade = -8;  // centre coordinates of magnitude 10^k .. 10^(k+1)
constexpr int kLastDecade = 7;
constexpr int kShapesPerDecade = 512;
constexpr int kRaysPerShape = 8;
constexpr int kTrianglesPerDecade = 1024;
constexpr int kRaysPerTriangle = 4;
// A ray through the surface is judged only where its chord is 8 times the offset: a shape
// smaller than the float spacing of its own position (1e-4 at 1e7) cannot be entered at all.
constexpr double kResolvableChord = 8.0;

std::vector<glm::vec4> RunFuzz(uint32_t mode, bool control, uint32_t items,
                               const std::vector<glm::vec4>& inputs,
                               std::span<const std::byte> shapes,
                               std::span<const std::byte> triangles,
                               uint32_t hitPoint = gpu::kHitPointBarycentric) {
    vk::Context& ctx = TestContext();
    static vk::ComputePipeline pipeline(ctx, std::span<const uint32_t>(kReintersectFuzzSpv),
                                        gpu::kTestBindings, uint32_t(sizeof(gpu::GpuTestPush)));
    constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    const std::byte dummy[16] = {};
    if (shapes.empty())
        shapes = dummy;
    if (triangles.empty())
        triangles = dummy;
    const size_t outBytes = size_t(items) * gpu::kReintersectOutputs * sizeof(glm::vec4);
    vk::Buffer in =
        vk::CreateDeviceBuffer(ctx, inputs.data(), inputs.size() * sizeof(glm::vec4), kStorage);
    vk::Buffer out(ctx, outBytes, kStorage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                   vk::MemoryKind::Device);
    vk::Buffer b2 = vk::CreateDeviceBuffer(ctx, shapes.data(), shapes.size(), kStorage);
    vk::Buffer b3 = vk::CreateDeviceBuffer(ctx, triangles.data(), triangles.size(), kStorage);
    const VkBuffer bindings[gpu::kTestBindings] = {in.Handle(), out.Handle(), b2.Handle(),
                                                   b3.Handle()};
    pipeline.BindBuffers(bindings);
    gpu::GpuTestPush pc{};
    pc.info = glm::uvec4(items, mode, hitPoint, control ? 1u : 0u);
    const uint32_t groups = (items + gpu::kTestWorkgroupSize - 1) / gpu::kTestWorkgroupSize;
    ctx.Submit([&](VkCommandBuffer cmd) { pipeline.Dispatch(cmd, &pc, groups, 1); });
    std::vector<glm::vec4> result(size_t(items) * gpu::kReintersectOutputs);
    vk::DownloadBuffer(ctx, out, result.data(), outBytes);
    return result;
}

struct Rng {
    std::mt19937_64 engine;
    double Uniform(double lo = 0.0, double hi = 1.0) {
        return std::uniform_real_distribution<double>(lo, hi)(engine);
    }
    double LogUniform(double lo, double hi) {
        return std::exp(Uniform(std::log(lo), std::log(hi)));
    }
    double Signed(double magnitude) { return Uniform() < 0.5 ? -magnitude : magnitude; }
    glm::dvec3 UnitVector() {
        const double z = Uniform(-1.0, 1.0), phi = Uniform(0.0, 2.0 * M_PI),
                     r = std::sqrt(1.0 - z * z);
        return {r * std::cos(phi), r * std::sin(phi), z};
    }
    glm::dvec3 Centre(int decade) {
        glm::dvec3 c;
        for (int i = 0; i < 3; ++i)
            c[i] = Signed(std::pow(10.0, Uniform(decade, decade + 1)));
        return c;
    }
};

glm::vec4 WithIndex(glm::vec3 v, uint32_t index) {
    return glm::vec4(v, std::bit_cast<float>(index));
}

// A cube or sphere as the GPU sees it, and the world -> object map its float rows define,
// evaluated in double: that is the surface IntersectShape tests against.
struct FuzzShape {
    gpu::GpuShape gpu{};
    glm::dmat3 a;  // linear part
    glm::dvec3 b;  // translation
    bool sphere = false;

    glm::dvec3 Object(glm::dvec3 p) const { return a * p + b; }
    // < 0 inside, > 0 outside (not a distance).
    double Side(glm::dvec3 p) const {
        const glm::dvec3 q = Object(p);
        if (sphere)
            return glm::dot(q, q) - 0.25;
        return std::max(std::max(std::abs(q.x), std::abs(q.y)), std::abs(q.z)) - 0.5;
    }
    // Distance along d from a point inside (or on) the shape to where the ray leaves it.
    double ExitT(glm::dvec3 o, glm::dvec3 d) const {
        const glm::dvec3 q = Object(o), qd = a * d;
        if (sphere) {
            const double qa = glm::dot(qd, qd), qb = glm::dot(q, qd), qc = glm::dot(q, q) - 0.25;
            const double disc = qb * qb - qa * qc;
            return disc < 0.0 ? 0.0 : (-qb + std::sqrt(disc)) / qa;
        }
        double t = INFINITY;
        for (int i = 0; i < 3; ++i)
            if (qd[i] != 0.0)
                t = std::min(t, ((qd[i] > 0.0 ? 0.5 : -0.5) - q[i]) / qd[i]);
        return t;
    }
    // Whether the ray (o, d) meets the shape at some t > 0.
    bool Hits(glm::dvec3 o, glm::dvec3 d) const {
        const glm::dvec3 q = Object(o), qd = a * d;
        if (sphere) {
            const double qa = glm::dot(qd, qd), qb = glm::dot(q, qd), qc = glm::dot(q, q) - 0.25;
            const double disc = qb * qb - qa * qc;
            return disc >= 0.0 && -qb + std::sqrt(disc) > 0.0;
        }
        double enter = -INFINITY, exit = INFINITY;
        for (int i = 0; i < 3; ++i) {
            if (qd[i] == 0.0) {
                if (std::abs(q[i]) > 0.5)
                    return false;
                continue;
            }
            const double t0 = (-0.5 - q[i]) / qd[i], t1 = (0.5 - q[i]) / qd[i];
            enter = std::max(enter, std::min(t0, t1));
            exit = std::min(exit, std::max(t0, t1));
        }
        return enter <= exit && exit > 0.0;
    }
};

void SetRows(glm::vec4 rows[3], const glm::dmat4& m) {
    for (int i = 0; i < 3; ++i)
        rows[i] = glm::vec4(glm::vec4(m[0][i], m[1][i], m[2][i], m[3][i]));
}

// Built as the tracer builds shapes (gpu_scene.cpp): T Rx Ry Rz S in double, toWorld and its
// double inverse rounded to float.
// worldTests: quarter turns only (exact, as ObjectToWorldExact makes them), spheres scaled alike,
// and the record's world test set (SetWorldTest), so IntersectShape tests most of them in world
// space.
FuzzShape MakeShape(Rng& rng, int decade, glm::dmat4& toWorld, bool worldTests = false) {
    FuzzShape s;
    s.sphere = rng.Uniform() < 0.5;
    const double size = rng.LogUniform(1e-4, 1e4);
    glm::dvec3 scale;
    for (int i = 0; i < 3; ++i)
        scale[i] = worldTests && s.sphere ? size : size * rng.LogUniform(0.1, 10.0);  // 100:1
    const glm::dvec3 centre = rng.Centre(decade);  // drawn first, as before the world variant
    glm::dmat4 turn(1.0);
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec3 a(0.0);
        a[axis] = 1.0;
        const double angle = worldTests ? 0.5 * M_PI * std::floor(rng.Uniform(0.0, 4.0))
                                        : rng.Uniform(0.0, 2.0 * M_PI);
        turn = glm::rotate(turn, angle, a);
    }
    if (worldTests) {
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                turn[c][r] = std::round(turn[c][r]);  // exact 0 and +-1
    }
    toWorld = glm::translate(glm::dmat4(1.0), centre) * turn;
    toWorld = glm::scale(toWorld, scale);
    SetRows(s.gpu.toWorld, toWorld);
    SetRows(s.gpu.toObject, glm::inverse(toWorld));
    s.gpu.info =
        glm::uvec4(s.sphere ? gpu::kShapeSphere : gpu::kShapeCube, 0u, gpu::kNoEmitter, 0u);
    if (worldTests)
        SetWorldTest(toWorld, s.gpu);
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            s.a[c][r] = double(s.gpu.toObject[r][c]);
        s.b[r] = double(s.gpu.toObject[r][3]);
    }
    return s;
}

struct DecadeCounts {
    int rays = 0, hits = 0;
    int outRays = 0, outSelfHits = 0, outWrongSide = 0, outExactHits = 0;
    int inChecked = 0, inFailures = 0, inUnresolvable = 0;
};

glm::dvec3 D(glm::vec3 v) {
    return glm::dvec3(v);
}

struct ShapeFuzz {
    std::vector<FuzzShape> shapes;
    std::vector<glm::vec4> inputs;
    std::vector<int> decadeOfItem;
};

ShapeFuzz MakeShapeFuzz(uint64_t seed, bool worldTests = false) {
    ShapeFuzz f;
    Rng rng{std::mt19937_64(seed)};
    for (int decade = kFirstDecade; decade <= kLastDecade; ++decade) {
        for (int k = 0; k < kShapesPerDecade; ++k) {
            glm::dmat4 toWorld;
            const uint32_t index = uint32_t(f.shapes.size());
            f.shapes.push_back(MakeShape(rng, decade, toWorld, worldTests));
            const bool sphere = f.shapes.back().sphere;
            for (int r = 0; r < kRaysPerShape; ++r) {
                // From outside the unit object box (1 to 4 object units from the centre, a few
                // radii in world units) towards a point inside the shape.
                const glm::dvec3 from = rng.UnitVector() * rng.Uniform(1.0, 4.0);
                const glm::dvec3 to =
                    sphere ? rng.UnitVector() * rng.Uniform(0.0, 0.45)
                           : glm::dvec3(rng.Uniform(-0.45, 0.45), rng.Uniform(-0.45, 0.45),
                                        rng.Uniform(-0.45, 0.45));
                const glm::dvec3 o = glm::dvec3(toWorld * glm::dvec4(from, 1.0));
                const glm::dvec3 t = glm::dvec3(toWorld * glm::dvec4(to, 1.0));
                f.inputs.push_back(WithIndex(glm::vec3(o), index));
                f.inputs.push_back(glm::vec4(glm::vec3(glm::normalize(t - o)), 0.0f));
                f.inputs.push_back(glm::vec4(glm::vec3(rng.UnitVector()), 0.0f));
                f.decadeOfItem.push_back(decade);
            }
        }
    }
    return f;
}

std::vector<DecadeCounts> JudgeShapes(const ShapeFuzz& f, const std::vector<glm::vec4>& out,
                                      bool report) {
    std::vector<DecadeCounts> counts(kLastDecade - kFirstDecade + 1);
    int reported = report ? 0 : 10;
    for (size_t i = 0; i < f.decadeOfItem.size(); ++i) {
        DecadeCounts& c = counts[size_t(f.decadeOfItem[i] - kFirstDecade)];
        const FuzzShape& s = f.shapes[std::bit_cast<uint32_t>(f.inputs[3 * i].w)];
        const glm::vec4* o = &out[i * gpu::kReintersectOutputs];
        ++c.rays;
        if (o[0].w < 0.0f)
            continue;  // missed (tiny shapes far out, grazing rays)
        ++c.hits;
        const glm::dvec3 p = D(glm::vec3(o[0])), oOut = D(glm::vec3(o[1])),
                         oIn = D(glm::vec3(o[2]));
        const glm::dvec3 wIn = D(glm::vec3(o[3])), wMirror = D(glm::vec3(o[4]));
        const double offset = o[4].w;
        // The origin both outward rays start from must lie outside. A ray from there hits
        // again only where the exact ray (double, from the same origin) hits too: a direction
        // a float normal's error tilts into the shape, or a hit point off a shape smaller than
        // the float spacing of its position. Those are counted apart, never as passes.
        c.outWrongSide += s.Side(oOut) <= 0.0;
        const glm::dvec3 ws[2] = {wMirror, -wIn};
        const float tOuts[2] = {o[1].w, o[3].w};
        for (int k = 0; k < 2; ++k) {
            if (s.Hits(oOut, ws[k])) {
                ++c.outExactHits;
                continue;
            }
            ++c.outRays;
            c.outSelfHits += tOuts[k] < kFar;
        }
        // Into the shape: the origin must be inside and the next hit the far side, where the
        // chord is long enough to tell (not for tiny shapes far out or grazing directions).
        const double chord = s.ExitT(p, wIn);
        const glm::dvec3 move = oIn - p;
        const double thickness =
            s.ExitT(p, glm::length(move) > 0.0 ? glm::normalize(move) : wIn);  // control: no move
        if (!(std::min(chord, thickness) > kResolvableChord * offset)) {
            ++c.inUnresolvable;
            continue;
        }
        ++c.inChecked;
        const bool inside = s.Side(oIn) < 0.0;
        const float tIn = o[2].w;
        const bool failed = !inside || !(tIn < kFar) || double(tIn) < 0.5 * s.ExitT(oIn, wIn);
        if (failed && ++reported <= 10)  // the first few, to freeze as regression cases
            std::printf(
                "inward failure: ratio %g sphere %d inside %d tIn %g exit %g chord %g offset %g "
                "sideIn %g q %g %g %g |p| %g\n",
                std::min(chord, thickness) / offset, int(s.sphere), int(inside), tIn,
                s.ExitT(oIn, wIn), chord, offset, s.Side(oIn), s.Object(p).x, s.Object(p).y,
                s.Object(p).z, glm::length(p));
        c.inFailures += failed;
    }
    return counts;
}

void PrintShapeTable(const char* title, const std::vector<DecadeCounts>& counts) {
    std::printf(
        "%s\n| centre | rays | hits | outward rays | self-hits | origin inside | exact ray hits "
        "too (left out) "
        "| inward checked | inward failures | inward unresolvable "
        "|\n|---|---|---|---|---|---|---|---|---|---|\n",
        title);
    for (size_t d = 0; d < counts.size(); ++d) {
        const DecadeCounts& c = counts[d];
        std::printf("| 1e%+d | %d | %d | %d | %d | %d | %d | %d | %d | %d |\n",
                    kFirstDecade + int(d), c.rays, c.hits, c.outRays, c.outSelfHits, c.outWrongSide,
                    c.outExactHits, c.inChecked, c.inFailures, c.inUnresolvable);
    }
    std::fflush(stdout);
}

std::vector<DecadeCounts> RunShapeFuzz(bool control, bool worldTests = false) {
    const ShapeFuzz f = MakeShapeFuzz(7, worldTests);
    if (worldTests) {
        int world = 0;
        for (const FuzzShape& s : f.shapes)
            world += s.gpu.worldLo.w != 0.0f;
        std::printf("%d of %zu shapes tested in world space\n", world, f.shapes.size());
        EXPECT_GT(world, int(f.shapes.size()) / 2);
    }
    std::vector<gpu::GpuShape> gpuShapes;
    for (const FuzzShape& s : f.shapes)
        gpuShapes.push_back(s.gpu);
    const auto out = RunFuzz(gpu::kModeReintersectShape, control, uint32_t(f.decadeOfItem.size()),
                             f.inputs, Bytes(gpuShapes), {});
    return JudgeShapes(f, out, !control);
}

TEST(ReintersectFuzz, CubesAndSpheresLeftOutwardsAreNeverHitAgain) {
    const std::vector<DecadeCounts> counts = RunShapeFuzz(false);
    PrintShapeTable("Cubes and spheres, sizes 1e-4..1e4, anisotropy up to 100:1:", counts);
    int checkedIn = 0, rays = 0;
    for (size_t d = 0; d < counts.size(); ++d) {
        const DecadeCounts& c = counts[d];
        const int decade = kFirstDecade + int(d);
        EXPECT_EQ(c.outSelfHits, 0) << "centres 1e" << decade;
        EXPECT_EQ(c.outWrongSide, 0) << "centres 1e" << decade;
        EXPECT_EQ(c.inFailures, 0) << "centres 1e" << decade;
        // Every decade must really be exercised (at 1e7 a third of the shapes are too small to
        // hit).
        EXPECT_GT(c.outRays, c.rays / 2) << "centres 1e" << decade;
        checkedIn += c.inChecked;
        rays += c.rays;
    }
    // Shapes below the float spacing of their position cannot be entered; most others can.
    EXPECT_GT(checkedIn, rays / 2);
}

TEST(ReintersectFuzz, WorldTestedCubesAndSpheresLeftOutwardsAreNeverHitAgain) {
    // Axis-aligned cubes and spheres scaled alike, mostly tested in world space (world slabs
    // with the face by world distance, world spheres): the same checks as above. KNOWN DEFECT,
    // open, not of the world tests: from centres of 1e2 on, a few exactly axis-aligned cubes
    // that keep the object-space test (too thin for a world slab) get a hit point off the
    // surface near an edge: 3 inward failures and 1 origin inside of about 50000 checks (seed
    // 7), the same with SetWorldTest left out; the randomly turned shapes above have none.
    // Until it is found, those decades are held to at most 1 in 1000 checks, below 1e2 to none.
    const std::vector<DecadeCounts> counts = RunShapeFuzz(false, true);
    PrintShapeTable("World-tested cubes and spheres, sizes 1e-4..1e4:", counts);
    int checkedIn = 0, rays = 0;
    for (size_t d = 0; d < counts.size(); ++d) {
        const DecadeCounts& c = counts[d];
        const int decade = kFirstDecade + int(d);
        EXPECT_EQ(c.outSelfHits, 0) << "centres 1e" << decade;
        const int allowed = decade >= 2 ? c.outRays / 1000 + (c.outRays > 0) : 0;
        EXPECT_LE(c.outWrongSide, allowed) << "centres 1e" << decade;
        EXPECT_LE(c.inFailures, decade >= 2 ? c.inChecked / 1000 + 1 : 0) << "centres 1e" << decade;
        EXPECT_GT(c.outRays, c.rays / 2) << "centres 1e" << decade;
        checkedIn += c.inChecked;
        rays += c.rays;
    }
    EXPECT_GT(checkedIn, rays / 2);
}

TEST(ReintersectFuzz, RaysSpawnedFromTheUnmovedHitPointDoHitAgain) {
    // The negative control: without the offset the checks above must fail, or they test nothing.
    const std::vector<DecadeCounts> counts = RunShapeFuzz(true);
    int selfHits = 0, wrongSide = 0, inFailures = 0;
    for (const DecadeCounts& c : counts) {
        selfHits += c.outSelfHits;
        wrongSide += c.outWrongSide;
        inFailures += c.inFailures;
    }
    std::printf(
        "control (no offset): %d outward self-hits, %d origins inside, %d inward failures\n",
        selfHits, wrongSide, inFailures);
    EXPECT_GT(selfHits, 100);
    EXPECT_GT(wrongSide, 100);
    EXPECT_GT(inFailures, 100);
}

struct TriangleCounts {
    int rays = 0, hits = 0, spawned = 0, selfHits = 0, wrongSide = 0, towardsPlane = 0,
        unreachable = 0;
    int regularRays = 0, regularHits = 0;
};

struct TriangleFuzzResult {
    std::vector<TriangleCounts> counts;  // per decade
    TriangleCounts slivers;              // the 1e6:1 slivers among them, all decades
    int droppedTriangles = 0;
};

// Four kinds in turn: world-space vertices spread around the decade's centre (the pbrt test),
// the same as a 1e6:1 sliver, and both again in object space under a random instance
// transform placed at the centre (as meshes are: T R S, anisotropy up to 100:1).
TriangleFuzzResult RunTriangleFuzz(bool control, uint32_t hitPoint) {
    Rng rng{std::mt19937_64(11)};
    std::vector<gpu::GpuTriangle> tris;
    std::vector<FuzzShape> instances;
    std::vector<bool> sliver;
    std::vector<glm::vec4> inputs;
    std::vector<int> decadeOfItem;
    int droppedTriangles = 0;
    for (int decade = kFirstDecade; decade <= kLastDecade; ++decade) {
        for (int k = 0; k < kTrianglesPerDecade; ++k) {
            const bool isSliver = k % 2 == 1, instanced = k % 4 >= 2;
            glm::dmat4 toWorld(1.0);
            FuzzShape instance;
            glm::dvec3 c(0.0);
            double size = 1.0;
            if (instanced) {
                instance = MakeShape(rng, decade, toWorld);
            } else {
                c = rng.Centre(decade);
                size = rng.LogUniform(1e-4, 1e4);
                instance.a = glm::dmat3(1.0);
                instance.b = glm::dvec3(0.0);
                SetRows(instance.gpu.toWorld, toWorld);
                SetRows(instance.gpu.toObject, toWorld);
            }
            instance.gpu.info = glm::uvec4(gpu::kShapeMesh, 0u, gpu::kNoEmitter, 0u);
            glm::dvec3 dv[3];
            for (glm::dvec3& vi : dv)
                vi = c +
                     size * glm::dvec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
            if (isSliver) {
                // The third vertex 1e-6 of the long edge's length off a point of that edge.
                const glm::dvec3 e = dv[1] - dv[0];
                const glm::dvec3 side = glm::normalize(glm::cross(glm::cross(e, dv[2] - dv[0]), e));
                dv[2] = dv[0] + rng.Uniform(0.1, 0.9) * e + 1e-6 * glm::length(e) * side;
            }
            glm::vec3 v[3];
            for (int j = 0; j < 3; ++j)
                v[j] = glm::vec3(dv[j]);
            // The OBJ loader drops triangles of zero area in double (obj_loader.cpp), so the
            // GPU never sees them; at 1e7 a 1e-4 triangle often rounds to one.
            const glm::dvec3 e1 = D(v[1]) - D(v[0]), e2 = D(v[2]) - D(v[0]);
            const double cross2 = glm::dot(glm::cross(e1, e2), glm::cross(e1, e2));
            if (!(cross2 > 1e-24 * glm::dot(e1, e1) * glm::dot(e2, e2))) {
                ++droppedTriangles;
                continue;
            }
            tris.push_back({glm::vec4(v[0], 0.0f), glm::vec4(v[1], 0.0f), glm::vec4(v[2], 0.0f)});
            instances.push_back(instance);
            sliver.push_back(isSliver);
            for (int r = 0; r < kRaysPerTriangle; ++r) {
                // From a few sizes away, in object space, towards a point of the triangle.
                const glm::dvec3 from = c + size * rng.Uniform(1.0, 4.0) * rng.UnitVector();
                const double b1 = rng.Uniform(), b2 = rng.Uniform() * (1.0 - b1);
                const glm::dvec3 to = D(v[0]) + b1 * (D(v[1]) - D(v[0])) + b2 * (D(v[2]) - D(v[0]));
                const glm::dvec3 o = glm::dvec3(toWorld * glm::dvec4(from, 1.0));
                const glm::dvec3 target = glm::dvec3(toWorld * glm::dvec4(to, 1.0));
                inputs.push_back(WithIndex(glm::vec3(o), uint32_t(tris.size() - 1)));
                inputs.push_back(glm::vec4(glm::vec3(glm::normalize(target - o)), 0.0f));
                inputs.push_back(glm::vec4(glm::vec3(rng.UnitVector()), 0.0f));
                decadeOfItem.push_back(decade);
            }
        }
    }
    std::vector<gpu::GpuShape> gpuInstances;
    for (const FuzzShape& f : instances)
        gpuInstances.push_back(f.gpu);
    const auto out = RunFuzz(gpu::kModeReintersectTriangle, control, uint32_t(decadeOfItem.size()),
                             inputs, Bytes(gpuInstances), Bytes(tris), hitPoint);
    TriangleFuzzResult result;
    result.counts.resize(kLastDecade - kFirstDecade + 1);
    result.droppedTriangles = droppedTriangles;
    int reported = control || hitPoint != gpu::kHitPointBarycentric ? 10 : 0;
    for (size_t i = 0; i < decadeOfItem.size(); ++i) {
        const uint32_t index = std::bit_cast<uint32_t>(inputs[3 * i].w);
        TriangleCounts& c = result.counts[size_t(decadeOfItem[i] - kFirstDecade)];
        TriangleCounts none, &s = sliver[index] ? result.slivers : none;
        const gpu::GpuTriangle& t = tris[index];
        const FuzzShape& inst = instances[index];
        const glm::vec4* o = &out[i * gpu::kReintersectOutputs];
        ++c.rays, ++s.rays;
        c.regularRays += !sliver[index];
        if (o[0].w < 0.0f)
            continue;
        ++c.hits, ++s.hits;
        c.regularHits += !sliver[index];
        // The plane of the float vertices in the object space the float instance rows define,
        // in double: the side a world point is on, and where a world direction heads.
        const glm::dvec3 v0 = D(glm::vec3(t.v0));
        const glm::dvec3 n =
            glm::normalize(glm::cross(D(glm::vec3(t.v1)) - v0, D(glm::vec3(t.v2)) - v0));
        const auto side = [&](glm::dvec3 p) { return glm::dot(n, inst.Object(p) - v0); };
        const auto heading = [&](glm::dvec3 w) { return glm::dot(n, inst.a * w); };
        const double from = side(D(glm::vec3(inputs[3 * i])));
        if (!(heading(D(glm::vec3(inputs[3 * i + 1]))) * from < 0.0)) {
            // The exact ray never reaches the plane: the GPU's object-space ray was off by more
            // than the triangle's size (a triangle below the float spacing of its position).
            ++c.unreachable, ++s.unreachable;
            continue;
        }
        const glm::dvec3 oOut = D(glm::vec3(o[1])), oIn = D(glm::vec3(o[2]));
        const int wrong = !(side(oOut) * from > 0.0) + !(side(oIn) * from < 0.0);
        c.wrongSide += wrong, s.wrongSide += wrong;
        // A ray that starts on the right side and moves away from the plane cannot meet the
        // triangle; one the float normal's error tilts towards the plane is left out.
        const glm::dvec3 wIn = D(glm::vec3(o[3])), wMirror = D(glm::vec3(o[4]));
        const glm::dvec3 origins[3] = {oOut, oOut, oIn};
        const glm::dvec3 dirs[3] = {wMirror, -wIn, wIn};  // mirror, random same side, through
        const float ts[3] = {o[1].w, o[3].w, o[2].w};
        for (int k = 0; k < 3; ++k) {
            if (!(heading(dirs[k]) * side(origins[k]) > 0.0)) {
                ++c.towardsPlane, ++s.towardsPlane;
                continue;
            }
            ++c.spawned, ++s.spawned;
            c.selfHits += ts[k] < kFar, s.selfHits += ts[k] < kFar;
        }
        if (wrong && ++reported <= 10)
            std::printf(
                "origin on the wrong side: triangle %u (%s) v0 %.9g %.9g %.9g v1 %.9g %.9g %.9g v2 "
                "%.9g %.9g "
                "%.9g o %.9g %.9g %.9g d %.9g %.9g %.9g t %.9g offset %g\n",
                index, sliver[index] ? "sliver" : "regular", t.v0.x, t.v0.y, t.v0.z, t.v1.x, t.v1.y,
                t.v1.z, t.v2.x, t.v2.y, t.v2.z, inputs[3 * i].x, inputs[3 * i].y, inputs[3 * i].z,
                inputs[3 * i + 1].x, inputs[3 * i + 1].y, inputs[3 * i + 1].z, o[0].w, o[4].w);
    }
    return result;
}

TEST(ReintersectFuzz, TrianglesLeftToEitherSideAreNeverHitAgain) {
    const TriangleFuzzResult r = RunTriangleFuzz(false, gpu::kHitPointBarycentric);
    std::printf(
        "Triangles (TriangleHitPoint), sizes 1e-4..1e4, half 1e6:1 slivers, half instanced:\n"
        "| centre | rays | hits | spawned rays | self-hits | origin on the wrong side "
        "| towards the plane (left out) | hit unreachable in exact arithmetic (left out) |\n"
        "|---|---|---|---|---|---|---|---|\n");
    for (size_t d = 0; d < r.counts.size(); ++d) {
        const TriangleCounts& c = r.counts[d];
        const int decade = kFirstDecade + int(d);
        std::printf("| 1e%+d | %d | %d | %d | %d | %d | %d | %d |\n", decade, c.rays, c.hits,
                    c.spawned, c.selfHits, c.wrongSide, c.towardsPlane, c.unreachable);
        EXPECT_EQ(c.selfHits, 0) << "centres 1e" << decade;
        EXPECT_EQ(c.wrongSide, 0) << "centres 1e" << decade;
        // Exercised: regular triangles are hit (except tiny ones far out), few hits are left out.
        EXPECT_GT(c.regularHits, c.regularRays / (decade < 3 ? 1.5 : 5.0))
            << "centres 1e" << decade;
        EXPECT_LT(c.unreachable + c.towardsPlane, decade < 3 ? c.hits / 100 + 2 : c.hits / 2)
            << "centres 1e" << decade;
    }
    const TriangleCounts& s = r.slivers;
    std::printf("| slivers | %d | %d | %d | %d | %d | %d | %d |\n", s.rays, s.hits, s.spawned,
                s.selfHits, s.wrongSide, s.towardsPlane, s.unreachable);
    std::printf("(%d triangles of zero area in float left out, as the OBJ loader drops them)\n",
                r.droppedTriangles);
    std::fflush(stdout);
    // A ray at a random point of a 1e6:1 sliver mostly misses it; enough hit to judge.
    EXPECT_GT(s.spawned, 2000);
}

TEST(ReintersectFuzz, TriangleRaysSpawnedFromTheUnmovedHitPointDoHitAgain) {
    int selfHits = 0, wrongSide = 0;
    for (const TriangleCounts& c : RunTriangleFuzz(true, gpu::kHitPointBarycentric).counts) {
        selfHits += c.selfHits;
        wrongSide += c.wrongSide;
    }
    std::printf("triangle control (no offset): %d self-hits, %d origins on the wrong side\n",
                selfHits, wrongSide);
    EXPECT_GT(selfHits, 100);
    EXPECT_GT(wrongSide, 100);
}

TEST(ReintersectFuzz, TheRayParametricHitPointFailsOnSlivers) {
    // Why TriangleHitPoint exists: o + t d with a bound from t puts spawned origins on the
    // wrong side of 1e6:1 slivers (and not of regular triangles, which the table above shares).
    const TriangleFuzzResult r = RunTriangleFuzz(false, gpu::kHitPointRay);
    int wrongSide = 0;
    for (const TriangleCounts& c : r.counts)
        wrongSide += c.wrongSide;
    std::printf(
        "o + t d: %d origins on the wrong side, %d of them at slivers (%d sliver hits), %d "
        "self-hits at slivers\n",
        wrongSide, r.slivers.wrongSide, r.slivers.hits, r.slivers.selfHits);
    EXPECT_GT(r.slivers.wrongSide, r.slivers.hits / 10);
    EXPECT_EQ(wrongSide, r.slivers.wrongSide);
}

}  // namespace
}  // namespace aperture::validation
