#include "tracer/kernels/sampler_choice.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "shaders/shared/gpu_types.h"

namespace aperture {
namespace {

TEST(SamplerChoice, NamesRoundTrip) {
    for (const char* name : {"independent", "stratified", "sobol"})
        EXPECT_STREQ(SamplerName(ParseSampler(name)), name);
    for (const char* name : {"area", "solid-angle"}) {
        EXPECT_STREQ(LightSamplingName(ParseLightSampling(name)), name);
    }
    EXPECT_EQ(ParseSampler("independent"), gpu::kSamplerIndependent);
    EXPECT_THROW(ParseSampler("halton"), std::invalid_argument);
    EXPECT_THROW(ParseLightSampling("solid_angle"), std::invalid_argument);
}

TEST(SamplerChoice, StrataAlongXIsTheLargestDivisorUpToTheSquareRoot) {
    EXPECT_EQ(StrataAlongX(1), 1u);
    EXPECT_EQ(StrataAlongX(256), 16u);
    EXPECT_EQ(StrataAlongX(64), 8u);
    EXPECT_EQ(StrataAlongX(32), 4u);
    EXPECT_EQ(StrataAlongX(17), 1u);
    EXPECT_EQ(StrataAlongX(12), 3u);
    EXPECT_EQ(StrataAlongX(uint64_t(1) << 31), 32768u);
}

TEST(SamplerChoice, PackKeepsEachField) {
    const uint32_t m = PackSamplerMode(gpu::kSamplerSobol, gpu::kLightSamplingSolidAngle, 16);
    EXPECT_EQ(m & 0xfu, gpu::kSamplerSobol);
    EXPECT_EQ((m >> 4) & 0xfu, gpu::kLightSamplingSolidAngle);
    EXPECT_EQ(m >> 16, 16u);
    EXPECT_EQ(PackSamplerMode(gpu::kSamplerIndependent, gpu::kLightSamplingArea, 1), 1u << 16);
}

}  // namespace
}  // namespace aperture
