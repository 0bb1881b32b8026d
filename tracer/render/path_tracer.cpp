#include "tracer/render/path_tracer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "shaders/path_trace_meshes_spv.h"
#include "shaders/path_trace_spv.h"
#include "tracer/render/baked_kernel.h"
#include "tracer/render/batching.h"
#include "tracer/render/film.h"
#include "tracer/render/sampler_choice.h"
#include "tracer/vk/vk_check.h"

namespace aperture {

namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

// The kernel without triangle code for scenes of cubes and spheres only.
std::span<const uint32_t> KernelFor(const GpuSceneData& scene) {
    if (scene.meshes->triangles.empty()) return {kPathTraceSpv, sizeof(kPathTraceSpv) / sizeof(uint32_t)};
    return {kPathTraceMeshesSpv, sizeof(kPathTraceMeshesSpv) / sizeof(uint32_t)};
}

template <typename T>
vk::Buffer Upload(vk::Context& ctx, const std::vector<T>& v) {
    return vk::CreateDeviceBuffer(ctx, v.data(), v.size() * sizeof(T), kStorage);
}

// A uniform block's whole fixed-length array, the scene's records first and zeros after (the
// device may check that a bound range covers the block the shader declares).
template <typename T>
vk::Buffer UploadUniform(vk::Context& ctx, const std::vector<T>& v, size_t length) {
    std::vector<T> padded(length, T{});
    std::copy_n(v.begin(), std::min(v.size(), length), padded.begin());
    return vk::CreateDeviceBuffer(ctx, padded.data(), length * sizeof(T), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
}


// Makes one batch's shader writes visible to the next batch and to transfers.
void ComputeBarrier(VkCommandBuffer cmd, VkAccessFlags dstAccess, VkPipelineStageFlags dstStage) {
    const VkMemoryBarrier barrier{
        .sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER,
        .srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT,
        .dstAccessMask = dstAccess,
    };
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         dstStage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

}  // namespace

std::vector<uint64_t> RenderStats::PathsAlivePerBounce() const {
    std::vector<uint64_t> alive;
    // alive[b] = sum over k > b of histogram[k]; trailing zeros are dropped.
    uint64_t running = 0;
    for (size_t k = pathLengthHistogram.size(); k-- > 1;) {
        running += pathLengthHistogram[k];
        alive.insert(alive.begin(), running);
    }
    while (!alive.empty() && alive.back() == 0) alive.pop_back();
    return alive;
}

PathTracer::PathTracer(vk::Context& ctx, const GpuSceneData& scene)
    : ctx_(ctx),
      origin_(scene.origin),
      topIsLeafConstant_(scene.topNodes.size() == 1 ? 1u : 0u),
      motionBlurConstant_(scene.HasMotion() ? 1u : 0u),
      shapeCount_(uint32_t(scene.shapes.size())),
      materialCount_(uint32_t(scene.materials.size())),
      emitterCount_(uint32_t(scene.emitters.size())),
      shapes_(vk::CreateDeviceBuffer(ctx, scene.shapes.data(),
                                     scene.shapes.size() * sizeof(gpu::GpuShape), kStorage)),
      materials_(vk::CreateDeviceBuffer(ctx, scene.materials.data(),
                                        scene.materials.size() * sizeof(gpu::GpuMaterial), kStorage)),
      uniformShapes_(UploadUniform(ctx, scene.shapes, gpu::kMaxUniformShapes)),
      uniformMaterials_(UploadUniform(ctx, scene.materials, gpu::kMaxUniformMaterials)),
      emitters_(vk::CreateDeviceBuffer(ctx, scene.emitters.data(),
                                       scene.emitters.size() * sizeof(gpu::GpuEmitter), kStorage)),
      topNodes_(Upload(ctx, scene.topNodes)),
      topShapes_(Upload(ctx, scene.topShapes)),
      meshNodes_(Upload(ctx, scene.meshes->nodes)),
      triangles_(Upload(ctx, scene.meshes->triangles)),
      triangleNormals_(Upload(ctx, scene.meshes->normals)),
      emitterCdf_(Upload(ctx, scene.emitterCdf)),
      shapeMotion_(Upload(ctx, scene.shapeMotion)),
      cameraMotion_(vk::CreateDeviceBuffer(ctx, &scene.cameraMotion,
                                           scene.HasMotion() ? sizeof(scene.cameraMotion) : 0, kStorage)),
      kernel_(KernelFor(scene)),
      sceneFeatures_(FeaturesOf(scene)) {
    if (scene.HasMotion()) {
        cannotBake_ = "objects or the camera move during the shutter";
    } else if (CanBake(scene, &cannotBake_)) {
        bakeScene_ = std::make_unique<GpuSceneData>(scene);
    }
}

std::string PathTracer::GeometryMisfit(GeometryPlacement placement) const {
    return PlacementMisfit(placement, shapeCount_, materialCount_, ctx_.Limits());
}

KernelVariant PathTracer::VariantFor(const RenderSettings& s, const CameraBasis& camera) const {
    const GeometryPlacement geometry = GeometryMisfit(s.geometry).empty() ? s.geometry : GeometryPlacement::Storage;
    const bool regenerate = RegeneratesPaths(s.regenerate, ctx_.Info().type, s.maxDepth);
    if (s.kernel == KernelChoice::Generic) {
        return {.kind = KernelChoice::Generic, .geometry = geometry, .regeneratePaths = regenerate};
    }
    if (s.kernel == KernelChoice::Baked && !bakeScene_) {
        throw std::runtime_error("--kernel baked: cannot bake this scene: " + cannotBake_);
    }
    KernelVariant v{.kind = s.kernel, .features = sceneFeatures_, .geometry = geometry,
                    .regeneratePaths = regenerate};
    if (s.kernel == KernelChoice::Auto) v.kind = bakeScene_ ? KernelChoice::Baked : KernelChoice::Specialized;
    v.features.thinLens = camera.lensRadius > 0.0f;
    return v;
}

vk::ComputePipeline& PathTracer::PipelineFor(const KernelVariant& variant) {
    for (auto& [v, pipeline] : pipelines_) {
        if (v == variant) return *pipeline;
    }
    SpecializationValues values{};
    values[kSpecTopIsLeaf] = topIsLeafConstant_;
    values[kSpecMotionBlur] = motionBlurConstant_;
    values[kSpecRegeneratePaths] = variant.regeneratePaths ? 1u : 0u;
    const bool shared = variant.geometry == GeometryPlacement::Shared;
    values[kSpecGeometry] = uint32_t(variant.geometry);
    values[kSpecSharedShapes] = shared ? std::max(shapeCount_, 1u) : 1u;  // arrays of length >= 1
    values[kSpecSharedMaterials] = shared ? std::max(materialCount_, 1u) : 1u;
    SetFeatureConstants(variant.features, values);
    std::vector<uint32_t> baked;
    if (variant.kind == KernelChoice::Baked) baked = BakedKernel(*bakeScene_);
    const std::span<const uint32_t> spirv = baked.empty() ? kernel_ : std::span<const uint32_t>(baked);
    pipelines_.emplace_back(variant, std::make_unique<vk::ComputePipeline>(
                                         ctx_, spirv, gpu::kBindingCount,
                                         uint32_t(sizeof(gpu::GpuPushConstants)), values,
                                         gpu::kUniformBindingCount));
    return *pipelines_.back().second;
}

FilmSums PathTracer::Render(const RenderSettings& s, const CameraBasis& camera,
                            const ProgressFn& progress, const std::atomic<bool>* stop,
                            RenderStats* stats) {
    const size_t pixels = size_t(s.width) * size_t(s.height);
    const VkDeviceSize filmBytes = pixels * sizeof(glm::vec4);
    const VkBufferUsageFlags filmUsage =
        kStorage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    vk::Buffer sum(ctx_, filmBytes, filmUsage, vk::MemoryKind::Device);
    vk::Buffer sumSq(ctx_, filmBytes, filmUsage, vk::MemoryKind::Device);
    vk::Buffer counters(ctx_, sizeof(gpu::GpuCounters), filmUsage, vk::MemoryKind::Device);
    vk::Buffer countersHost(ctx_, sizeof(gpu::GpuCounters), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            vk::MemoryKind::Readback);
    const VkBuffer bindings[gpu::kBindingCount + gpu::kUniformBindingCount] = {
        shapes_.Handle(),   materials_.Handle(), emitters_.Handle(),  sum.Handle(),
        sumSq.Handle(),     counters.Handle(),   topNodes_.Handle(),  topShapes_.Handle(),
        meshNodes_.Handle(), triangles_.Handle(), triangleNormals_.Handle(), emitterCdf_.Handle(),
        shapeMotion_.Handle(), cameraMotion_.Handle(), uniformShapes_.Handle(), uniformMaterials_.Handle()};
    vk::ComputePipeline& pipeline = PipelineFor(VariantFor(s, camera));
    pipeline.BindBuffers(bindings);
    ctx_.Submit([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, sum.Handle(), 0, VK_WHOLE_SIZE, 0);
        vkCmdFillBuffer(cmd, sumSq.Handle(), 0, VK_WHOLE_SIZE, 0);
    });

    gpu::GpuPushConstants pc{};
    FillCamera(camera, s.width, s.height, pc);
    pc.eye = glm::vec4(glm::vec3(glm::dvec3(camera.eye) - origin_), pc.eye.w);
    pc.params = glm::uvec4(s.seed, s.maxDepth, shapeCount_, emitterCount_);
    // --sampler, --light-sampling (sampler_choice.h): the stratified sampler stratifies the
    // whole render's samples per pixel, of which this call may be a chunk.
    const int64_t strata = std::clamp<int64_t>(s.samplerSamples > 0 ? s.samplerSamples : s.firstSample + s.spp, 1,
                                               int64_t(1) << 31);
    pc.mode = glm::uvec4(s.integrator, s.injectNanEvery,
                         PackSamplerMode(s.sampler, s.lightSampling, StrataAlongX(uint64_t(strata))),
                         uint32_t(strata));
    const uint32_t groupsX = (uint32_t(s.width) + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize;
    const uint32_t groupsY = (uint32_t(s.height) + gpu::kWorkgroupSize - 1) / gpu::kWorkgroupSize;

    RenderStats local;
    local.pathLengthHistogram.assign(gpu::kPathLengthBins, 0);
    const int64_t maxBatch = MaxBatchForRayCounter(pixels, s.maxDepth);
    int64_t done = 0;
    int64_t batch = 1;
    const double start = NowSeconds();
    while (done < s.spp && !(stop && stop->load())) {
        int64_t count = std::min(batch, s.spp - done);
        if (s.timeLimit > 0.0) {
            const double elapsed = NowSeconds() - start;
            if (elapsed >= s.timeLimit) break;
            // Shrink the last batch so the render ends near the time limit.
            if (done > 0) {
                const double perSample = elapsed / double(done);
                count = std::clamp<int64_t>(int64_t((s.timeLimit - elapsed) / perSample), 1, count);
            }
        }
        pc.image.z = uint32_t(s.firstSample + done);  // the shader's sample index (32-bit)
        pc.image.w = uint32_t(count);
        const double t0 = NowSeconds();
        ctx_.Submit([&](VkCommandBuffer cmd) {
            vkCmdFillBuffer(cmd, counters.Handle(), 0, VK_WHOLE_SIZE, 0);
            ComputeBarrier(cmd, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                           VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
            pipeline.Dispatch(cmd, &pc, groupsX, groupsY);
            ComputeBarrier(cmd, VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
            const VkBufferCopy region{.size = sizeof(gpu::GpuCounters)};
            vkCmdCopyBuffer(cmd, counters.Handle(), countersHost.Handle(), 1, &region);
        });
        const double batchSeconds = NowSeconds() - t0;
        countersHost.Invalidate();
        gpu::GpuCounters c;
        std::memcpy(&c, countersHost.Mapped(), sizeof(c));
        AddBatchCounters(c, local);
        done += count;
        if (progress) progress(done, NowSeconds() - start);
        batch = NextBatchSize(s.targetBatchSeconds, batchSeconds, count, maxBatch);
    }
    local.seconds = NowSeconds() - start;

    if (stats) *stats = local;
    return DownloadFilmSums(ctx_, sum, sumSq, s.width, s.height, done);
}

}  // namespace aperture
