// Runs the GLSL test kernels of shaders/tests/ on the default Vulkan device (lavapipe in
// CI): they #include the tracer's lib/*.glsl, so the tests here exercise the shipped SPIR-V
// code paths, and the host does the statistics in double precision.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <span>
#include <vector>

#include "shaders/tests/test_types.h"
#include "tracer/vk/compute_pipeline.h"
#include "tracer/vk/context.h"

namespace aperture::validation {

/// One Vulkan context for the whole test process (device creation costs ~0.1 s on lavapipe).
vk::Context& TestContext();

enum class TestKernel { Sampling, Bsdf, Emitter, Sampler };

struct KernelCall {
    uint32_t mode = 0;
    uint32_t count = 0;           // items (threads); at most kMaxItems
    uint32_t outputsPerItem = 1;  // vec4s each item writes
    uint32_t sampleOffset = 0;    // second RNG coordinate: lets a test draw fresh batches
    uint32_t selector = 0;        // material index or emitter count (info.w)
    uint32_t seed = 0;
    glm::vec4 params[2] = {glm::vec4(0.0f), glm::vec4(0.0f)};
    std::span<const glm::vec4> inputs;
    std::span<const std::byte> binding2;  // materials or shapes
    std::span<const std::byte> binding3;  // emitters
};

class GlslHarness {
public:
    static constexpr uint32_t kMaxItems = 1u << 22;  // 65536 workgroups of 64

    explicit GlslHarness(TestKernel kernel);
    ~GlslHarness();

    /// Dispatches the kernel once and returns count * outputsPerItem vec4s.
    std::vector<glm::vec4> Run(const KernelCall& call);

private:
    std::unique_ptr<vk::ComputePipeline> pipeline_;
};

template <typename T>
std::span<const std::byte> Bytes(const std::vector<T>& v) {
    return std::as_bytes(std::span<const T>(v));
}

}  // namespace aperture::validation
