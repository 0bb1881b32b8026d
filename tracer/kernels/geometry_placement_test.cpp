// Geometry placement (`--geometry`, geometry_placement.h): names, which scenes fit each
// placement on which device limits, and what Auto picks. The megakernel's
// geometry_placement_render_test.cpp checks that every placement renders what storage renders.
#include "tracer/kernels/geometry_placement.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace aperture {
namespace {

constexpr GeometryPlacement kPlacements[] = {GeometryPlacement::Storage, GeometryPlacement::Uniform,
                                             GeometryPlacement::Shared};

TEST(GeometryPlacement, NamesRoundTripAndBadNamesAreNamed) {
    for (GeometryPlacement p : kPlacements)
        EXPECT_EQ(ParseGeometryPlacement(GeometryPlacementName(p)), p);
    try {
        ParseGeometryPlacement("global");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("storage, uniform or shared, got 'global'"),
                  std::string::npos)
            << e.what();
    }
}

TEST(GeometryPlacement, MisfitFollowsTheArraysAndTheDeviceLimits) {
    VkPhysicalDeviceLimits limits{};
    limits.maxUniformBufferRange = 65536;
    limits.maxComputeSharedMemorySize = 32768;
    EXPECT_EQ(PlacementMisfit(GeometryPlacement::Storage, 100000, 100000, limits), "");
    EXPECT_EQ(PlacementMisfit(GeometryPlacement::Uniform, gpu::kMaxUniformShapes,
                              gpu::kMaxUniformMaterials, limits),
              "");
    EXPECT_NE(PlacementMisfit(GeometryPlacement::Uniform, gpu::kMaxUniformShapes + 1, 9, limits),
              "");
    EXPECT_NE(PlacementMisfit(GeometryPlacement::Uniform, 9, gpu::kMaxUniformMaterials + 1, limits),
              "");
    EXPECT_EQ(PlacementMisfit(GeometryPlacement::Shared, 9, 9, limits), "");
    // The sample scene's 9 + 9 records are 2160 B; 32 KiB holds about 130 of each.
    EXPECT_EQ(PlacementMisfit(GeometryPlacement::Shared, 130, 130, limits), "");
    EXPECT_NE(PlacementMisfit(GeometryPlacement::Shared, 140, 140, limits), "");
    EXPECT_NE(PlacementMisfit(GeometryPlacement::Shared, 300, 2, limits), "");
    EXPECT_NE(PlacementMisfit(GeometryPlacement::Shared, 0, 1, limits), "");
    limits.maxUniformBufferRange = 16384;  // the Vulkan minimum: the fixed arrays do not fit
    EXPECT_NE(
        PlacementMisfit(GeometryPlacement::Uniform, 9, 9, limits).find("maxUniformBufferRange"),
        std::string::npos);
    limits.maxComputeSharedMemorySize = 1024;
    EXPECT_NE(PlacementMisfit(GeometryPlacement::Shared, 9, 9, limits).find("shared memory"),
              std::string::npos);
}

TEST(GeometryPlacement, AutoPicksUniformOnCpuDevicesWhenTheSceneFits) {
    VkPhysicalDeviceLimits limits{};
    limits.maxUniformBufferRange = 65536;
    limits.maxComputeSharedMemorySize = 32768;
    EXPECT_EQ(AutoPlacement(VK_PHYSICAL_DEVICE_TYPE_CPU, 9, 9, limits), GeometryPlacement::Uniform);
    EXPECT_EQ(AutoPlacement(VK_PHYSICAL_DEVICE_TYPE_CPU, gpu::kMaxUniformShapes + 1, 9, limits),
              GeometryPlacement::Storage);
    EXPECT_EQ(AutoPlacement(VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, 9, 9, limits),
              GeometryPlacement::Storage);
    EXPECT_EQ(AutoPlacement(VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, 9, 9, limits),
              GeometryPlacement::Storage);
    limits.maxUniformBufferRange = 16384;
    EXPECT_EQ(AutoPlacement(VK_PHYSICAL_DEVICE_TYPE_CPU, 9, 9, limits), GeometryPlacement::Storage);
}

}  // namespace
}  // namespace aperture
