#include "tracer/kernels/kernel_features.h"

#include <stdexcept>

namespace aperture {

std::string KernelFeatures::Name() const {
    std::string name;
    auto add = [&](bool on, const char* part) {
        if (!on)
            return;
        if (!name.empty())
            name += "+";
        name += part;
    };
    add(mirror, "mirror");
    add(dielectric, "glass");
    add(phong, "phong");
    add(medium, "medium");
    add(thinLens, "lens");
    return name.empty() ? "none" : name;
}

bool RegeneratesPaths(RegenerateChoice choice, VkPhysicalDeviceType device, uint32_t maxDepth) {
    if (choice != RegenerateChoice::Auto)
        return choice == RegenerateChoice::On;
    return device != VK_PHYSICAL_DEVICE_TYPE_CPU && maxDepth >= 4;
}

bool WorkgroupCountersPay(VkPhysicalDeviceType device) {
    return device != VK_PHYSICAL_DEVICE_TYPE_CPU;
}

bool LightDensityReusePays(VkPhysicalDeviceType device) {
    return device != VK_PHYSICAL_DEVICE_TYPE_CPU;
}

uint32_t DefaultLightSampling(VkPhysicalDeviceType device) {
    return device == VK_PHYSICAL_DEVICE_TYPE_CPU ? gpu::kLightSamplingMixed
                                                 : gpu::kLightSamplingSolidAngle;
}

BakeChoices BakeChoicesFor(VkPhysicalDeviceType device) {
    const bool cpu = device == VK_PHYSICAL_DEVICE_TYPE_CPU;
    return {.recordSelects = cpu, .slabAxisFirst = !cpu};
}

std::string KernelVariant::Name() const {
    if (kind == KernelChoice::Generic)
        return "generic";
    return std::string(KernelChoiceName(kind)) + " " + features.Name();
}

KernelFeatures FeaturesOf(const GpuSceneData& scene) {
    KernelFeatures f{.mirror = false,
                     .dielectric = false,
                     .phong = false,
                     .medium = false,
                     .thinLens = true,
                     .sphereEmitter = false,
                     .cubeEmitter = false};
    for (const gpu::GpuEmitter& e : scene.emitters) {
        f.sphereEmitter |= e.info.y == gpu::kShapeSphere;
        f.cubeEmitter |= e.info.y == gpu::kShapeCube;
    }
    // Only materials some shape uses: the sample scene defines a glass it never applies.
    std::vector<bool> used(scene.materials.size(), false);
    for (const gpu::GpuShape& s : scene.shapes) {
        if (s.info.y < used.size())
            used[s.info.y] = true;
    }
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        if (!used[i])
            continue;
        const gpu::GpuMaterial& m = scene.materials[i];
        const bool glass = gpu::MirrorOrDielectricProbability(m) > gpu::MirrorProbability(m);
        f.mirror |= gpu::MirrorProbability(m) > 0.0f;
        f.dielectric |= glass;
        f.phong |= gpu::PhongExponent(m) > 0.0f || gpu::PhongLobeProbability(m) > 0.0f;
        const bool medium =
            m.medium.r > 0.0f || m.medium.g > 0.0f || m.medium.b > 0.0f || m.medium.a > 0.0f;
        f.medium |= glass && medium;
    }
    return f;
}

void SetFeatureConstants(const KernelFeatures& features, SpecializationValues& values) {
    values[gpu::kSpecHasMirror] = features.mirror ? 1u : 0u;
    values[gpu::kSpecHasDielectric] = features.dielectric ? 1u : 0u;
    values[gpu::kSpecHasPhong] = features.phong ? 1u : 0u;
    values[gpu::kSpecHasMedium] = features.medium ? 1u : 0u;
    values[gpu::kSpecHasThinLens] = features.thinLens ? 1u : 0u;
    values[gpu::kSpecHasSphereEmitter] = features.sphereEmitter ? 1u : 0u;
    values[gpu::kSpecHasCubeEmitter] = features.cubeEmitter ? 1u : 0u;
}

}  // namespace aperture
