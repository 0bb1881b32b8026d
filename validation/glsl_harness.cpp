#include "validation/glsl_harness.h"

#include <bit>
#include <stdexcept>

#include "shaders/bsdf_eval_spv.h"
#include "shaders/emitter_eval_spv.h"
#include "shaders/sampler_eval_spv.h"
#include "shaders/sampling_eval_spv.h"
#include "tracer/vk/buffer.h"

namespace aperture::validation {

namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

template <size_t N>
std::span<const uint32_t> Words(const uint32_t (&spv)[N]) {
    return std::span<const uint32_t>(spv, N);
}

std::span<const uint32_t> KernelSpirv(TestKernel kernel) {
    switch (kernel) {
        case TestKernel::Sampling:
            return Words(kSamplingEvalSpv);
        case TestKernel::Bsdf:
            return Words(kBsdfEvalSpv);
        case TestKernel::Emitter:
            return Words(kEmitterEvalSpv);
        case TestKernel::Sampler:
            return Words(kSamplerEvalSpv);
    }
    throw std::invalid_argument("unknown test kernel");
}

}  // namespace

vk::Context& TestContext() {
    static std::unique_ptr<vk::Context> ctx = vk::Context::Create({});
    return *ctx;
}

GlslHarness::GlslHarness(TestKernel kernel)
    : pipeline_(std::make_unique<vk::ComputePipeline>(TestContext(), KernelSpirv(kernel),
                                                      gpu::kTestBindings,
                                                      uint32_t(sizeof(gpu::GpuTestPush)))) {}

GlslHarness::~GlslHarness() = default;

std::vector<glm::vec4> GlslHarness::Run(const KernelCall& call) {
    if (call.count == 0 || call.count > kMaxItems)
        throw std::invalid_argument("GlslHarness: bad item count");
    vk::Context& ctx = TestContext();
    const size_t outBytes = size_t(call.count) * call.outputsPerItem * sizeof(glm::vec4);
    vk::Buffer inputs =
        vk::CreateDeviceBuffer(ctx, call.inputs.data(), call.inputs.size_bytes(), kStorage);
    vk::Buffer outputs(ctx, outBytes, kStorage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                       vk::MemoryKind::Device);
    vk::Buffer b2 =
        vk::CreateDeviceBuffer(ctx, call.binding2.data(), call.binding2.size(), kStorage);
    vk::Buffer b3 =
        vk::CreateDeviceBuffer(ctx, call.binding3.data(), call.binding3.size(), kStorage);
    const VkBuffer bindings[gpu::kTestBindings] = {inputs.Handle(), outputs.Handle(), b2.Handle(),
                                                   b3.Handle()};
    pipeline_->BindBuffers(bindings);

    gpu::GpuTestPush pc{};
    pc.info = glm::uvec4(call.count, call.mode, call.sampleOffset, call.selector);
    pc.params[0] = call.params[0];
    pc.params[1] = call.params[1];
    pc.params[2] = glm::vec4(0.0f, 0.0f, 0.0f, std::bit_cast<float>(call.seed));
    const uint32_t groups = (call.count + gpu::kTestWorkgroupSize - 1) / gpu::kTestWorkgroupSize;
    ctx.Submit([&](VkCommandBuffer cmd) { pipeline_->Dispatch(cmd, &pc, groups, 1); });

    std::vector<glm::vec4> out(size_t(call.count) * call.outputsPerItem);
    vk::DownloadBuffer(ctx, outputs, out.data(), outBytes);
    return out;
}

}  // namespace aperture::validation
