// A scene whose samples are NaN on exactly the left half of the image, for the tests of the
// kernels' NaN guard (shaders/lib/sample_accumulation.glsl): the guard must count each
// non-finite sample once and keep it out of the film. The NaN comes from the scene's data, so
// the kernels under test are the ones users run, with no hook of their own.
#pragma once

#include "tracer/model/gpu_scene.h"
#include "tracer/scene/scene.h"

namespace aperture::testing {

/// Two emitting walls fill the view of a camera at the origin looking down -z, meeting in the
/// plane x = 0 through the eye. Every camera ray ends on the wall of its side (the rays of the
/// left half have a direction with x < 0; the slab test puts the wall on the other side of the
/// eye at t = 0), and an emitter ends the path, so no sample sees both walls. The right wall
/// shines 0.5 in every channel.
Scene SplitWallsScene(int resolution);

/// SplitWallsScene's GPU scene with the left wall's emission NaN: of a render of `spp` samples
/// per pixel, exactly resolution / 2 * resolution * spp samples are NaN (resolution even), and
/// every sample of the right half is 0.5.
GpuSceneData NanLeftWall(const Scene& splitWalls);

}  // namespace aperture::testing
