// The tracer's remainder lobe (diffuse + normalised Phong) and Fresnel term, run on the
// default Vulkan device through shaders/tests/bsdf_eval.comp: chi-square of SampleRemainder
// against PdfRemainder at incident angles down to grazing, sample/eval/pdf consistency with
// the closed forms, energy, reciprocity, and the dielectric's R + T = 1 including TIR.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tracer/model/gpu_scene.h"
#include "validation/chi2.h"
#include "validation/glsl_harness.h"
#include "validation/tier.h"

namespace aperture::validation {
namespace {

constexpr double kPi = std::numbers::pi;

struct LobeCase {
    const char* name;
    glm::vec3 kd;
    glm::vec3 ks;
    float exponent;
};

const LobeCase kLobes[] = {
    {"Diffuse", glm::vec3(0.8f), glm::vec3(0.0f), 0.0f},
    {"DiffusePhong4", glm::vec3(0.5f), glm::vec3(0.5f), 4.0f},
    {"DiffusePhong30", glm::vec3(0.2f), glm::vec3(0.7f), 30.0f},
    {"Phong200", glm::vec3(0.0f), glm::vec3(1.0f), 200.0f},
};
const float kCosIncident[] = {1.0f, 0.7f, 0.3f, 0.05f};
// One family over every chi-square test here (lobes x angles x two normal orientations).
const double kAlpha = SidakAlpha(0.01, 4 * 4 * 2);

gpu::GpuMaterial MakeMaterial(const LobeCase& c) {
    Material m;
    m.rgb = c.kd;
    m.specRgb = c.ks;
    m.specExponent = c.exponent;
    return ResolveMaterial(m);  // the host's folding into the shader's mixture, also under test
}

GlslHarness& Harness() {
    static GlslHarness h(TestKernel::Bsdf);
    return h;
}

// Closed forms of the remainder lobe in double (red channel), from the README's model.
double HostEval(const gpu::GpuMaterial& m, glm::dvec3 n, glm::dvec3 wo, glm::dvec3 wi) {
    if (glm::dot(n, wi) <= 0.0)
        return 0.0;
    double f = m.diffuse.r / kPi;
    if (m.phong.a > 0.0f) {
        const double c = std::max(0.0, glm::dot(glm::reflect(-wo, n), wi));
        f += m.phong.r * (m.phong.a + 2.0) / (2.0 * kPi) * std::pow(c, double(m.phong.a));
    }
    return f;
}
double HostPdf(const gpu::GpuMaterial& m, glm::dvec3 n, glm::dvec3 wo, glm::dvec3 wi) {
    const double cosI = glm::dot(n, wi);
    if (cosI <= 0.0)
        return 0.0;
    double pdf = (1.0 - m.lobe.x) * cosI / kPi;
    if (m.lobe.x > 0.0f) {
        const double c = std::max(0.0, glm::dot(glm::reflect(-wo, n), wi));
        pdf += m.lobe.x * (m.phong.a + 1.0) / (2.0 * kPi) * std::pow(c, double(m.phong.a));
    }
    return pdf;
}

struct Samples {
    std::vector<glm::vec4> raw;  // per sample: (wi, ok), (f.r, pdf, f.b, 0)
    uint32_t count = 0;
};

Samples SampleLobe(const gpu::GpuMaterial& m, glm::vec3 n, glm::vec3 wo, uint32_t count,
                   uint32_t seed = 2024) {
    const std::vector<gpu::GpuMaterial> mats = {m};
    KernelCall call;
    call.mode = gpu::kModeSampleRemainder;
    call.count = count;
    call.outputsPerItem = 2;
    call.seed = seed;
    call.params[0] = glm::vec4(wo, 0.0f);
    call.params[1] = glm::vec4(n, 0.0f);
    call.binding2 = Bytes(mats);
    return {Harness().Run(call), count};
}

// f and pdf of the shipped GLSL at (wo, wi) pairs, and reversed.
std::vector<glm::vec4> EvalPairs(const gpu::GpuMaterial& m, glm::vec3 n,
                                 const std::vector<glm::vec4>& pairs) {
    const std::vector<gpu::GpuMaterial> mats = {m};
    KernelCall call;
    call.mode = gpu::kModeEvalRemainder;
    call.count = uint32_t(pairs.size() / 2);
    call.outputsPerItem = 2;
    call.params[1] = glm::vec4(n, 0.0f);
    call.inputs = pairs;
    call.binding2 = Bytes(mats);
    return Harness().Run(call);
}

glm::vec3 Incident(float cosTheta, float nz) {
    return {std::sqrt(1.0f - cosTheta * cosTheta), 0.0f, nz * cosTheta};
}

class RemainderLobe : public ::testing::TestWithParam<std::tuple<int, int, bool>> {
protected:
    void SetUp() override {
        const auto [lobe, angle, flipped] = GetParam();
        lobe_ = kLobes[lobe];
        material_ = MakeMaterial(lobe_);
        // Flipped: the shading normal is -z (a hit from inside, or the far side of a shape);
        // it exercises FrameFromNormal's other branch.
        normal_ = glm::vec3(0.0f, 0.0f, flipped ? -1.0f : 1.0f);
        wo_ = Incident(kCosIncident[angle], normal_.z);
        seed_ = uint32_t(100 * lobe + 10 * angle + (flipped ? 1 : 0));
    }
    uint32_t seed_ = 0;
    LobeCase lobe_;
    gpu::GpuMaterial material_;
    glm::vec3 normal_, wo_;
};

TEST_P(RemainderLobe, SampleMatchesPdfChiSquare) {
    const uint32_t count = TierValue(1u << 20, 1u << 22);
    const Samples s = SampleLobe(material_, normal_, wo_, count, seed_);
    // Sharp lobes need finer integration: at exponent 200 the lobe is 0.07 rad wide.
    Chi2Grid grid = Chi2Grid::Spherical(101, 50, lobe_.exponent > 50.0f ? 17 : 5);
    // Bin in the shading frame (normal at +z) so the horizon is a cell edge.
    const double flip = normal_.z;
    for (uint32_t i = 0; i < count; ++i) {
        const glm::vec4 w = s.raw[2 * i];
        if (w.w > 0.0f)
            grid.AddDirection({w.x, w.y, flip * w.z});
    }
    std::vector<glm::vec4> pairs;
    pairs.reserve(2 * grid.Nodes().size());
    for (const glm::dvec2& p : grid.Nodes()) {
        const glm::dvec3 d = FromSpherical(p);
        pairs.push_back(glm::vec4(wo_, 0.0f));
        pairs.push_back(glm::vec4(float(d.x), float(d.y), float(flip * d.z), 0.0f));
    }
    const std::vector<glm::vec4> fp = EvalPairs(material_, normal_, pairs);
    std::vector<double> density(grid.Nodes().size());
    for (size_t k = 0; k < density.size(); ++k)
        density[k] = fp[2 * k].y;  // the GLSL pdf
    const Chi2Report r = grid.Test(density, count);
    EXPECT_TRUE(r.Passed(kAlpha)) << r.Describe();
    std::printf("%s cos(wo)=%.2f n.z=%+.0f: %s\n", lobe_.name, wo_.z * normal_.z, normal_.z,
                r.Describe().c_str());
}

TEST_P(RemainderLobe, SampleEvalPdfAgreeWithClosedForms) {
    const uint32_t count = 1u << 16;
    const Samples s = SampleLobe(material_, normal_, wo_, count);
    size_t nonFinite = 0, accepted = 0;
    double albedo = 0.0;
    for (uint32_t i = 0; i < count; ++i) {
        const glm::vec4 w = s.raw[2 * i], fp = s.raw[2 * i + 1];
        if (!std::isfinite(w.x + w.y + w.z + fp.x + fp.y))
            ++nonFinite;
        if (w.w <= 0.0f) {
            // Rejected samples lie below the surface, where f and pdf vanish.
            EXPECT_LE(glm::dot(glm::vec3(w), normal_), 0.0f);
            continue;
        }
        ++accepted;
        const glm::dvec3 wi = glm::normalize(glm::dvec3(w));
        EXPECT_NEAR(glm::length(glm::vec3(w)), 1.0f, 1e-5f);
        const double f = HostEval(material_, normal_, wo_, wi),
                     pdf = HostPdf(material_, normal_, wo_, wi);
        ASSERT_GT(fp.y, 0.0f) << "accepted sample with zero pdf";
        EXPECT_NEAR(fp.x, f, 2e-3 * std::max(1.0, f)) << "eval at sample " << i;
        EXPECT_NEAR(fp.y, pdf, 2e-3 * std::max(1.0, pdf)) << "pdf at sample " << i;
        const double weight = fp.x * glm::dot(wi, glm::dvec3(normal_)) / fp.y;
        EXPECT_NEAR(weight, f * glm::dot(wi, glm::dvec3(normal_)) / pdf,
                    2e-3 * std::max(1.0, weight));
        albedo += weight;
        if (testing::Test::HasFailure())
            return;
    }
    EXPECT_EQ(nonFinite, 0u);
    albedo /= count;
    // Energy: the directional albedo never exceeds 1 (pbrt allows 1.01 for noise).
    EXPECT_LE(albedo, 1.01) << lobe_.name;
    if (lobe_.exponent == 0.0f) {
        // Pure diffuse: every weight is exactly rho, so the estimate is rho to round-off.
        EXPECT_NEAR(albedo, lobe_.kd.r, 1e-4);
        EXPECT_EQ(accepted, count);
    }
}

INSTANTIATE_TEST_SUITE_P(LobesAnglesSides, RemainderLobe,
                         ::testing::Combine(::testing::Range(0, 4), ::testing::Range(0, 4),
                                            ::testing::Bool()),
                         [](const auto& info) {
                             return std::string(kLobes[std::get<0>(info.param)].name) + "_cos" +
                                    std::to_string(
                                        int(100 * kCosIncident[std::get<1>(info.param)])) +
                                    (std::get<2>(info.param) ? "_below" : "_above");
                         });

TEST(RemainderLobeEnergy, NormalisedPhongHasUnitAlbedoAtNormalIncidence) {
    // (e + 2) / (2 pi) cos^e(theta) cos(theta) integrates to exactly 1 when wo = n.
    for (float e : {1.0f, 10.0f, 100.0f}) {
        const gpu::GpuMaterial m = MakeMaterial({"Phong", glm::vec3(0.0f), glm::vec3(1.0f), e});
        const uint32_t count = 1u << 18;
        const Samples s = SampleLobe(m, {0, 0, 1}, {0, 0, 1}, count);
        double sum = 0.0, sumSq = 0.0;
        for (uint32_t i = 0; i < count; ++i) {
            if (s.raw[2 * i].w <= 0.0f)
                continue;
            const double w = s.raw[2 * i + 1].x * s.raw[2 * i].z / s.raw[2 * i + 1].y;
            sum += w;
            sumSq += w * w;
        }
        const double mean = sum / count, se = std::sqrt((sumSq / count - mean * mean) / count);
        EXPECT_NEAR(mean, 1.0, 4.0 * se + 1e-4) << "exponent " << e;
    }
}

TEST(RemainderLobeEnergy, MixtureAlbedosAreScaledBelowOne) {
    // RGB 0.8 plus SPECRGB 0.6: the host scales both so no channel sums past 1.
    Material m;
    m.rgb = glm::vec3(0.8f);
    m.specRgb = glm::vec3(0.6f);
    m.specExponent = 20.0f;
    const gpu::GpuMaterial g = ResolveMaterial(m);
    EXPECT_NEAR(g.diffuse.r + g.phong.r, 1.0f, 1e-6f);
    EXPECT_NEAR(g.diffuse.r / g.phong.r, 0.8f / 0.6f, 1e-5f);
}

TEST(RemainderLobeReciprocity, EvalIsSymmetricForDiffuseAndPhong) {
    // f(wo, wi) = f(wi, wo): trivially for Lambert; for this Phong lobe because
    // dot(reflect(-wo, n), wi) = dot(reflect(-wi, n), wo). (The pdf is not symmetric.)
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<glm::vec4> pairs;
    for (int i = 0; i < 4096; ++i) {
        for (int k = 0; k < 2; ++k) {
            const float z = std::max(1e-3f, u(rng)), phi = 2.0f * float(kPi) * u(rng),
                        r = std::sqrt(1.0f - z * z);
            pairs.push_back({r * std::cos(phi), r * std::sin(phi), z, 0.0f});
        }
    }
    for (const LobeCase& c : kLobes) {
        const std::vector<glm::vec4> out = EvalPairs(MakeMaterial(c), {0, 0, 1}, pairs);
        size_t checked = 0;
        for (size_t i = 0; i < out.size() / 2; ++i) {
            const float f = out[2 * i].x, fr = out[2 * i + 1].x;
            if (f < 1e-6f && fr < 1e-6f)
                continue;
            EXPECT_NEAR(f, fr, 1e-5f * std::max(1.0f, f)) << c.name << " pair " << i;
            ++checked;
        }
        EXPECT_GT(checked, 200u)
            << c.name;  // Phong200 alone is non-zero only near the mirror pairs
    }
}

// Host Fresnel in double: reflectance and, independently, transmittance from the
// transmission amplitudes, so R + T = 1 is a real check and not 1 - R.
void HostFresnel(double cosI, double eta, double* r, double* t) {
    const double sin2T = (1.0 - cosI * cosI) / (eta * eta);
    if (sin2T >= 1.0) {
        *r = 1.0;
        *t = 0.0;
        return;
    }
    const double cosT = std::sqrt(1.0 - sin2T);
    const double rs = (cosI - eta * cosT) / (cosI + eta * cosT),
                 rp = (eta * cosI - cosT) / (eta * cosI + cosT);
    const double ts = 2.0 * cosI / (cosI + eta * cosT), tp = 2.0 * cosI / (eta * cosI + cosT);
    *r = 0.5 * (rs * rs + rp * rp);
    *t = eta * cosT / cosI * 0.5 * (ts * ts + tp * tp);
}

std::vector<float> GpuFresnel(const std::vector<glm::vec4>& in) {
    KernelCall call;
    call.mode = gpu::kModeFresnel;
    call.count = uint32_t(in.size());
    call.inputs = in;
    const std::vector<glm::vec4> out = Harness().Run(call);
    std::vector<float> r;
    for (const glm::vec4& o : out)
        r.push_back(o.x);
    return r;
}

TEST(Fresnel, ReflectancePlusTransmittanceIsOneIncludingTir) {
    std::vector<glm::vec4> in;
    for (float eta : {1.5f, 1.0f / 1.5f, 1.33f, 2.4f, 1.0f / 2.4f}) {
        for (int i = 1; i <= 1000; ++i)
            in.push_back({float(i) / 1000.0f, eta, 0, 0});
    }
    const std::vector<float> r = GpuFresnel(in);
    size_t tir = 0;
    for (size_t i = 0; i < in.size(); ++i) {
        double rh, th;
        HostFresnel(in[i].x, in[i].y, &rh, &th);
        EXPECT_NEAR(rh + th, 1.0, 1e-9) << "host identity";
        EXPECT_NEAR(r[i] + th, 1.0, 1e-5) << "cos " << in[i].x << " eta " << in[i].y;
        if (th == 0.0) {
            ++tir;
            EXPECT_EQ(r[i], 1.0f) << "total internal reflection must reflect everything";
        }
    }
    EXPECT_GT(tir, 1000u);  // both eta < 1 cases pass their critical angle
}

TEST(Fresnel, ClosedFormsAndEdgeCasesAreFinite) {
    std::vector<glm::vec4> in;
    const float etas[] = {1.5f, 1.33f, 2.4f, 1.0f / 1.5f};
    for (float eta : etas)
        in.push_back({1.0f, eta, 0, 0});
    const float critical =
        std::sqrt(1.0f - 1.0f / (1.5f * 1.5f));  // cos of the critical angle, eta 1/1.5
    in.push_back({0.0f, 1.5f, 0, 0});
    in.push_back({0.0f, 1.0f / 1.5f, 0, 0});
    in.push_back({critical, 1.0f / 1.5f, 0, 0});
    in.push_back({std::nextafter(critical, 0.0f), 1.0f / 1.5f, 0, 0});
    in.push_back({1.0f, 1.0f, 0, 0});
    const std::vector<float> r = GpuFresnel(in);
    for (int i = 0; i < 4; ++i) {
        const double e = etas[i];
        EXPECT_NEAR(r[i], (e - 1) * (e - 1) / ((e + 1) * (e + 1)), 1e-6)
            << "normal incidence, eta " << e;
    }
    for (float v : r)
        EXPECT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f) << v;
    EXPECT_FLOAT_EQ(r[4], 1.0f);  // grazing
    EXPECT_FLOAT_EQ(r[5], 1.0f);
    EXPECT_GT(r[6], 0.99f);          // at the critical angle
    EXPECT_EQ(r[7], 1.0f);           // just past it
    EXPECT_NEAR(r[8], 0.0f, 1e-7f);  // index-matched: invisible
}

}  // namespace
}  // namespace aperture::validation
