// Tests of the path samplers (shaders/lib/sampler.glsl) through shaders/tests/sampler_eval.comp:
// the structure each promises (Sobol: (0, m, 2)-nets for every 2^m prefix of a pixel;
// stratified: one sample per stratum), and what unbiasedness needs: each dimension uniform
// over pixels (chi-square), and different dimension groups independent, within a pixel
// (lobe against Fresnel choice, one bounce against the next) and across pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "shaders/shared/gpu_types.h"
#include "tracer/kernels/sampler_choice.h"
#include "validation/glsl_harness.h"
#include "validation/statistics.h"

namespace aperture::validation {
namespace {

// The dimension layout of shaders/lib/sampler_layout.glsl (bounce 0 and bounce 1).
constexpr uint32_t kFirstBounce = 5, kPerBounce = 13, kLobe = 0, kSubLobe = 1, kBsdf = 2,
                   kRoulette = 12;
constexpr uint32_t kSamplers[] = {gpu::kSamplerIndependent, gpu::kSamplerStratified,
                                  gpu::kSamplerSobol};
// Chi-square tests in this file: 3 samplers x 4 uniformity/independence tests.
const double kAlpha = SidakAlpha(0.01, 12);

struct Draw {
    double a, bx, by, c;  // SampleDim1(dim), SampleDim2(dim), SampleDim1(dim2)
};

std::vector<Draw> Draws(uint32_t sampler, uint32_t spp, uint32_t pixels, uint32_t dim,
                        uint32_t dim2, uint32_t firstPixel = 7, uint32_t seed = 1234) {
    static GlslHarness harness(TestKernel::Sampler);
    KernelCall call{.mode = sampler,
                    .count = spp * pixels,
                    .sampleOffset = firstPixel,
                    .selector = dim,
                    .seed = seed};
    call.params[0] = glm::vec4(float(spp), float(StrataAlongX(spp)), float(dim2), 0.0f);
    std::vector<Draw> out;
    for (const glm::vec4& v : harness.Run(call))
        out.push_back({v.x, v.y, v.z, v.w});
    return out;
}

TEST(Sampler, ValuesLieInTheUnitInterval) {
    for (uint32_t sampler : kSamplers) {
        for (const Draw& d :
             Draws(sampler, 64, 256, kFirstBounce + kBsdf, kFirstBounce + kRoulette)) {
            for (double v : {d.a, d.bx, d.by, d.c}) {
                ASSERT_GE(v, 0.0) << SamplerName(sampler);
                ASSERT_LT(v, 1.0) << SamplerName(sampler);
            }
        }
    }
}

// Every elementary interval of area 2^-m (2^i by 2^(m-i) cells) holds exactly one point of
// the first 2^m samples of a pixel: Owen scrambling and the index shuffle keep Sobol's nets.
TEST(Sampler, SobolPairIsA0m2NetForEveryPowerOfTwoPrefix) {
    for (uint32_t pixel : {0u, 1u, 12345u}) {
        const std::vector<Draw> d =
            Draws(gpu::kSamplerSobol, 1024, 1, kFirstBounce + kBsdf, 0, pixel);
        for (uint32_t m = 0; m <= 10; ++m) {
            const uint32_t n = 1u << m;
            for (uint32_t i = 0; i <= m; ++i) {
                std::vector<int> cells(n, 0);
                for (uint32_t k = 0; k < n; ++k) {
                    const uint32_t x = uint32_t(d[k].bx * double(1u << i)),
                                   y = uint32_t(d[k].by * double(1u << (m - i)));
                    ++cells[(y << i) + x];
                }
                for (int c : cells)
                    ASSERT_EQ(c, 1)
                        << "pixel " << pixel << ", 2^" << m << " points, 2^" << i << " columns";
                // The 1D dimension: one point per interval of 2^-m.
                std::vector<int> strata(n, 0);
                for (uint32_t k = 0; k < n; ++k)
                    ++strata[uint32_t(d[k].a * n)];
                for (int c : strata)
                    ASSERT_EQ(c, 1) << "1D, 2^" << m << " points";
            }
        }
    }
}

TEST(Sampler, StratifiedPutsOneSampleInEachStratum) {
    for (uint32_t spp : {1u, 7u, 12u, 16u, 64u, 100u}) {
        const std::vector<Draw> d =
            Draws(gpu::kSamplerStratified, spp, 3, kFirstBounce + kBsdf, kFirstBounce + kLobe);
        const uint32_t sx = StrataAlongX(spp), sy = spp / sx;
        for (uint32_t p = 0; p < 3; ++p) {
            std::vector<int> line(spp, 0), line2(spp, 0), grid(spp, 0);
            for (uint32_t k = 0; k < spp; ++k) {
                const Draw& s = d[p * spp + k];
                ++line[uint32_t(s.a * spp)];
                ++line2[uint32_t(s.c * spp)];
                ++grid[uint32_t(s.by * sy) * sx + uint32_t(s.bx * sx)];
            }
            for (uint32_t k = 0; k < spp; ++k) {
                ASSERT_EQ(line[k], 1) << spp << " spp, 1D stratum " << k;
                ASSERT_EQ(line2[k], 1) << spp << " spp, second 1D stratum " << k;
                ASSERT_EQ(grid[k], 1) << spp << " spp, 2D stratum " << k;
            }
        }
    }
}

// Pearson chi-square of a 2D histogram against the uniform density.
ChiSquareResult Uniform2D(const std::vector<std::pair<double, double>>& points, int bins) {
    std::vector<double> observed(size_t(bins * bins), 0.0);
    for (const auto& [x, y] : points)
        observed[size_t(int(y * bins) * bins + int(x * bins))] += 1.0;
    const std::vector<double> expected(observed.size(),
                                       double(points.size()) / double(bins * bins));
    return PearsonChiSquare(observed, expected);
}

void ExpectUniform(const std::string& what, const std::vector<std::pair<double, double>>& points,
                   int bins) {
    const ChiSquareResult r = Uniform2D(points, bins);
    std::printf("%s: chi2 %.1f, dof %d, p %.3g\n", what.c_str(), r.statistic, r.dof, r.pValue);
    EXPECT_TRUE(r.Valid()) << what;
    EXPECT_GT(r.pValue, kAlpha) << what;
}

// One sample index across many pixels: each 2D dimension pair uniform.
TEST(Sampler, EachDimensionIsUniformOverPixels) {
    for (uint32_t sampler : kSamplers) {
        const std::vector<Draw> d =
            Draws(sampler, 16, 1u << 16, kFirstBounce + kBsdf, kFirstBounce + kRoulette);
        std::vector<std::pair<double, double>> bsdf, sample5;
        for (size_t i = 0; i < d.size(); ++i) {
            bsdf.push_back({d[i].bx, d[i].by});
            if (i % 16 == 5)
                sample5.push_back({d[i].a, d[i].c});
        }
        ExpectUniform(std::string(SamplerName(sampler)) + " BSDF pair, all samples", bsdf, 32);
        ExpectUniform(std::string(SamplerName(sampler)) + " 1D pair, sample 5 of every pixel",
                      sample5, 16);
    }
}

// Within one pixel's samples: the lobe choice against the Fresnel choice, and a dimension of
// bounce 0 against the same of bounce 1, jointly uniform. A sampler that reused a number for
// both (or one bounce's numbers for the next) fails here: its points lie on a diagonal.
TEST(Sampler, DimensionGroupsAreIndependentWithinAPixel) {
    const uint32_t spp = 4096, pixels = 16;
    for (uint32_t sampler : kSamplers) {
        const std::vector<Draw> lobes =
            Draws(sampler, spp, pixels, kFirstBounce + kLobe, kFirstBounce + kSubLobe);
        const std::vector<Draw> bounces = Draws(sampler, spp, pixels, kFirstBounce + kSubLobe,
                                                kFirstBounce + kPerBounce + kSubLobe);
        std::vector<std::pair<double, double>> a, b;
        for (const Draw& d : lobes)
            a.push_back({d.a, d.c});
        for (const Draw& d : bounces)
            b.push_back({d.a, d.c});
        ExpectUniform(std::string(SamplerName(sampler)) + " lobe x sub-lobe in a pixel", a, 16);
        ExpectUniform(std::string(SamplerName(sampler)) + " bounce 0 x bounce 1 in a pixel", b, 16);
    }
}

TEST(Sampler, SeedsGiveDifferentReplicas) {
    for (uint32_t sampler : kSamplers) {
        const std::vector<Draw> a = Draws(sampler, 16, 64, kFirstBounce + kBsdf, 0, 7, 1);
        const std::vector<Draw> b = Draws(sampler, 16, 64, kFirstBounce + kBsdf, 0, 7, 2);
        int same = 0;
        for (size_t i = 0; i < a.size(); ++i)
            same += a[i].bx == b[i].bx;
        EXPECT_LT(same, 8) << SamplerName(sampler);
    }
}

}  // namespace
}  // namespace aperture::validation
