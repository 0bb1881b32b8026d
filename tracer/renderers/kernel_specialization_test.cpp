// KernelSpecialization, the one place both integrators' pipelines take their build and their
// specialization constants from, and the ids themselves (shaders/shared/spec_constants.h):
// every kernel's SPIR-V is read for its SpecId decorations, so an id that two kernels (or
// two libraries) declared under different names fails here.
#include "tracer/kernels/kernel_specialization.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <set>
#include <span>
#include <string>

#include "shaders/path_trace_meshes_spv.h"
#include "shaders/path_trace_spv.h"
#include "shaders/shared/spec_constants.h"
#include "shaders/wf_accumulate_spv.h"
#include "shaders/wf_compact_scan_spv.h"
#include "shaders/wf_compact_spv.h"
#include "shaders/wf_extend_meshes_spv.h"
#include "shaders/wf_extend_spv.h"
#include "shaders/wf_generate_spv.h"
#include "shaders/wf_setup_spv.h"
#include "shaders/wf_shade_meshes_spv.h"
#include "shaders/wf_shade_spv.h"
#include "shaders/wf_sort_spv.h"
#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/renderers/wavefront/wavefront_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"

namespace aperture {
namespace {

using testing::CameraBlock;
using testing::MaterialBlock;
using testing::ObjectBlock;

template <size_t N>
std::span<const uint32_t> Spirv(const uint32_t (&code)[N]) {
    return {code, N};
}

// SpecId -> the name (OpName) of the constant it decorates, for one SPIR-V module.
std::map<uint32_t, std::string> SpecIds(std::span<const uint32_t> words) {
    constexpr uint32_t kOpName = 5, kOpDecorate = 71, kDecorationSpecId = 1;
    std::map<uint32_t, std::string> names;  // result id -> name
    std::map<uint32_t, uint32_t> specIds;   // result id -> SpecId
    for (size_t i = 5; i < words.size();) {
        const uint32_t count = words[i] >> 16, op = words[i] & 0xffffu;
        if (count == 0 || i + count > words.size())
            break;
        if (op == kOpName) {
            names[words[i + 1]] = reinterpret_cast<const char*>(&words[i + 2]);
        } else if (op == kOpDecorate && words[i + 2] == kDecorationSpecId) {
            specIds[words[i + 1]] = words[i + 3];
        }
        i += count;
    }
    std::map<uint32_t, std::string> byId;
    for (const auto& [target, id] : specIds)
        byId[id] = names[target];
    return byId;
}

TEST(SpecConstants, EachIdMeansOneThingInEveryKernel) {
    const std::map<uint32_t, std::string> expected = {
        {gpu::kSpecTopIsLeaf, "kTopIsLeaf"},
        {gpu::kSpecHasMirror, "kHasMirror"},
        {gpu::kSpecHasDielectric, "kHasDielectric"},
        {gpu::kSpecHasPhong, "kHasPhong"},
        {gpu::kSpecHasMedium, "kHasMedium"},
        {gpu::kSpecHasThinLens, "kHasThinLens"},
        {gpu::kSpecHasSphereEmitter, "kHasSphereEmitter"},
        {gpu::kSpecHasCubeEmitter, "kHasCubeEmitter"},
        {gpu::kSpecMotionBlur, "kMotionBlur"},
        {gpu::kSpecGeometry, "kGeometryPlacement"},
        {gpu::kSpecSharedShapes, "kSharedShapes"},
        {gpu::kSpecSharedMaterials, "kSharedMaterials"},
        {gpu::kSpecRegeneratePaths, "kRegeneratePaths"},
        {gpu::kSpecCompaction, "kCompaction"},
        {gpu::kSpecMaterialSort, "kMaterialSort"},
        {gpu::kSpecScanPhase, "kPhase"},
        {gpu::kSpecSampler, "kSamplerKind"},
        {gpu::kSpecLightSampling, "kLightSamplingKind"},
        {gpu::kSpecWorkgroupCounters, "kWorkgroupCounters"},
        {gpu::kSpecAdaptive, "kAdaptive"},
        {gpu::kSpecReuseLightDensity, "kReuseLightDensity"}};
    const std::pair<const char*, std::span<const uint32_t>> kernels[] = {
        {"path_trace", Spirv(kPathTraceSpv)},
        {"path_trace_meshes", Spirv(kPathTraceMeshesSpv)},
        {"wf_setup", Spirv(kWfSetupSpv)},
        {"wf_generate", Spirv(kWfGenerateSpv)},
        {"wf_extend", Spirv(kWfExtendSpv)},
        {"wf_extend_meshes", Spirv(kWfExtendMeshesSpv)},
        {"wf_sort", Spirv(kWfSortSpv)},
        {"wf_shade", Spirv(kWfShadeSpv)},
        {"wf_shade_meshes", Spirv(kWfShadeMeshesSpv)},
        {"wf_compact", Spirv(kWfCompactSpv)},
        {"wf_compact_scan", Spirv(kWfCompactScanSpv)},
        {"wf_accumulate", Spirv(kWfAccumulateSpv)}};
    std::set<uint32_t> seen;
    for (const auto& [name, words] : kernels) {
        for (const auto& [id, constant] : SpecIds(words)) {
            ASSERT_LT(id, gpu::kSpecCount) << name << ": " << constant;
            ASSERT_TRUE(expected.count(id))
                << name << ": id " << id << " (" << constant << ") is undeclared";
            EXPECT_EQ(constant, expected.at(id)) << name << ": id " << id;
            seen.insert(id);
        }
    }
    // The path step's constants reach both integrators' shade kernels.
    const auto shade = SpecIds(Spirv(kWfShadeSpv)), mega = SpecIds(Spirv(kPathTraceSpv));
    for (uint32_t id = gpu::kSpecHasMirror; id <= gpu::kSpecHasMedium; ++id) {
        EXPECT_TRUE(shade.count(id) && mega.count(id)) << id;
    }
    for (uint32_t id : {gpu::kSpecSampler, gpu::kSpecLightSampling, gpu::kSpecHasSphereEmitter,
                        gpu::kSpecHasCubeEmitter}) {
        EXPECT_TRUE(shade.count(id) && mega.count(id)) << id;
    }
    // Both kernels that add samples to the film choose where the counters gather.
    EXPECT_TRUE(SpecIds(Spirv(kWfAccumulateSpv)).count(gpu::kSpecWorkgroupCounters) &&
                mega.count(gpu::kSpecWorkgroupCounters));
    EXPECT_EQ(seen.size(), expected.size());  // every declared id is used somewhere
}

Scene MirrorScene(const std::string& aperture = "") {
    const std::string text = MaterialBlock(0, "1 1 1", 0, 0, 0, 5) +
                             MaterialBlock(1, "0.5 0.5 0.5", 1, 0, 0, 0) +
                             MaterialBlock(2, "0 0 0", 0, 1, 1.5, 0) +  // defined, unused
                             CameraBlock(8, 45.0f, "0 0 5", "0 0 -1") + aperture +
                             ObjectBlock(0, "sphere", 0, "0 3 0", "0 0 0", "1 1 1") +
                             ObjectBlock(1, "cube", 1, "0 0 0", "0 0 0", "3 3 3");
    return ParseSceneText(text, "mirror.txt", ".");
}

TEST(KernelSpecialization, ValuesCarryTheVariant) {
    const Scene scene = MirrorScene();
    const KernelSpecialization k(BuildGpuScene(scene, 0));
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, 8, 8);
    const VkPhysicalDeviceLimits& limits = vk::DefaultContext().Limits();
    const KernelVariant v =
        k.VariantFor(KernelChoice::Specialized, GeometryPlacement::Shared, true, camera, limits);
    EXPECT_EQ(v.features.Name(), "mirror");  // the unused glass is not a feature
    const SpecializationValues values = k.Values(v);
    EXPECT_EQ(values[gpu::kSpecTopIsLeaf], 1u);  // two shapes: one leaf
    EXPECT_EQ(values[gpu::kSpecHasMirror], 1u);
    EXPECT_EQ(values[gpu::kSpecHasDielectric], 0u);
    EXPECT_EQ(values[gpu::kSpecHasThinLens], 0u);
    EXPECT_EQ(values[gpu::kSpecMotionBlur], 0u);
    EXPECT_EQ(values[gpu::kSpecGeometry], gpu::kPlacementShared);
    EXPECT_EQ(values[gpu::kSpecSharedShapes], 2u);
    EXPECT_EQ(values[gpu::kSpecSharedMaterials], 3u);
    EXPECT_EQ(values[gpu::kSpecRegeneratePaths], 1u);
    EXPECT_EQ(values[gpu::kSpecCompaction], 0u);         // the wavefront's host sets its own
    EXPECT_EQ(values[gpu::kSpecWorkgroupCounters], 1u);  // the variant's default
    KernelVariant cpu = v;
    cpu.workgroupCounters = false;
    EXPECT_EQ(k.Values(cpu)[gpu::kSpecWorkgroupCounters], 0u);
    const SpecializationValues generic = k.Values(
        k.VariantFor(KernelChoice::Generic, GeometryPlacement::Storage, false, camera, limits));
    for (uint32_t id = gpu::kSpecHasMirror; id <= gpu::kSpecHasThinLens; ++id)
        EXPECT_EQ(generic[id], 1u) << id;
    EXPECT_EQ(generic[gpu::kSpecSharedShapes], 1u);
    EXPECT_EQ(generic[gpu::kSpecSampler], gpu::kSamplerIndependent);  // the defaults
    EXPECT_EQ(generic[gpu::kSpecLightSampling], gpu::kLightSamplingArea);
    // The estimator is a constant of every kernel build, generic included.
    for (KernelChoice kind : {KernelChoice::Generic, KernelChoice::Specialized}) {
        const SpecializationValues sobol =
            k.Values(k.VariantFor(kind, GeometryPlacement::Storage, false, camera, limits,
                                  gpu::kSamplerSobol, gpu::kLightSamplingSolidAngle));
        EXPECT_EQ(sobol[gpu::kSpecSampler], gpu::kSamplerSobol);
        EXPECT_EQ(sobol[gpu::kSpecLightSampling], gpu::kLightSamplingSolidAngle);
    }
}

TEST(KernelSpecialization, BothIntegratorsPickTheSameBuild) {
    const Scene scene = MirrorScene();
    const GpuSceneData data = BuildGpuScene(scene, 0);
    MegakernelRenderer mega(vk::DefaultContext(), data);
    WavefrontRenderer wave(vk::DefaultContext(), data);
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, 8, 8);
    for (KernelChoice kernel :
         {KernelChoice::Auto, KernelChoice::Generic, KernelChoice::Specialized}) {
        RenderSettings s{.width = 8,
                         .height = 8,
                         .kernel = kernel,
                         .geometry = GeometryPlacement::Uniform,
                         .regenerate = RegenerateChoice::Off};
        const KernelVariant m = mega.VariantFor(s, camera), w = wave.VariantFor(s, camera);
        EXPECT_EQ(m, w) << KernelChoiceName(kernel);
        // Counters behind barriers on GPUs only (WorkgroupCountersPay).
        EXPECT_EQ(m.workgroupCounters,
                  vk::DefaultContext().Info().type != VK_PHYSICAL_DEVICE_TYPE_CPU);
    }
    EXPECT_EQ(wave.VariantFor({.kernel = KernelChoice::Auto}, camera).kind, KernelChoice::Baked);
}

TEST(KernelSpecialization, MegakernelRecordsGpuTime) {
    // Both integrators report the GPU time of their batches (the benchmarks' clock).
    const Scene scene = MirrorScene();
    MegakernelRenderer tracer(vk::DefaultContext(), BuildGpuScene(scene, 0));
    RenderStats stats;
    tracer.Render({.width = 8, .height = 8, .spp = 4}, ComputeCameraBasis(scene.camera, 0, 8, 8),
                  {}, nullptr, &stats);
    if (vk::DefaultContext().TimestampValidBits() == 0)
        GTEST_SKIP() << "the queue has no timestamps";
    EXPECT_GT(stats.gpuSeconds, 0.0);
    EXPECT_LT(stats.gpuSeconds, 10.0 * stats.seconds + 1.0);
}

}  // namespace
}  // namespace aperture
