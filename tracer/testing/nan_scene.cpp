#include "tracer/testing/nan_scene.h"

#include <limits>
#include <stdexcept>

#include "tracer/scene/parser.h"
#include "tracer/testing/test_scenes.h"

namespace aperture::testing {

Scene SplitWallsScene(int resolution) {
    if (resolution <= 0 || resolution % 2 != 0)
        throw std::invalid_argument("SplitWallsScene: the resolution must be even");
    // Material 0 (the left wall) is poisoned by NanLeftWall; material 1 is the right wall.
    return ParseSceneText(MaterialBlock(0, "1 1 1", 0, 0, 0, 1) +
                              MaterialBlock(1, "0.5 0.5 0.5", 0, 0, 0, 1) +
                              CameraBlock(resolution, 45.0f, "0 0 0", "0 0 -1") +
                              ObjectBlock(0, "cube", 0, "-50 0 -10", "0 0 0", "100 100 1") +
                              ObjectBlock(1, "cube", 1, "50 0 -10", "0 0 0", "100 100 1"),
                          "split_walls.txt", ".");
}

GpuSceneData NanLeftWall(const Scene& splitWalls) {
    GpuSceneData data = BuildGpuScene(splitWalls, 0);
    // The left wall's material is the one shining 1 (the GPU's order of materials is its own).
    int poisoned = 0;
    for (gpu::GpuMaterial& m : data.materials) {
        if (m.emission.r == 1.0f) {
            const float nan = std::numeric_limits<float>::quiet_NaN();
            m.emission = glm::vec4(nan, nan, nan, m.emission.a);
            ++poisoned;
        }
    }
    if (poisoned != 1)
        throw std::invalid_argument("NanLeftWall: not the scene of SplitWallsScene");
    return data;
}

}  // namespace aperture::testing
