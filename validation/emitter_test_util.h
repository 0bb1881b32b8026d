// Shared by the emitter tests (emitter_test.cpp: area sampling, the power table) and the
// light-sampling tests (light_sampling_test.cpp: --light-sampling solid-angle): scenes of one
// rotated, unevenly scaled emitter, the GLSL harness calls that draw NEE samples and evaluate
// the MIS density (shaders/tests/emitter_eval.comp), the shape's affine map in double, and the
// two chi-square checks both files run.
#pragma once

#include <glm/glm.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "shaders/shared/gpu_types.h"
#include "tracer/model/gpu_scene.h"
#include "validation/glsl_harness.h"

namespace aperture::validation::emitter_testing {

constexpr double kPi = std::numbers::pi;
// The chi-square tests of both files (15 in all) share one family-wise alpha.
double Alpha();

// Material 0 emits 2, material 1 emits 7, the camera at z = 30; `objects` are OBJECT blocks.
GpuSceneData BuildScene(const std::string& objects);
// An ellipsoid (kEllipsoid) or a box, rotated and scaled unevenly, so the area Jacobian varies.
inline const char* const kEllipsoid = "sphere";
std::string OneShape(const std::string& type);
// OneShape("cube") turned a quarter about y: axis-aligned, so solid-angle sampling takes it by
// its world bounds and world faces (lib/box_faces.glsl), as the sample scene's light.
std::string WorldBox();
GlslHarness& Harness();

struct EmitterSamples {
    std::vector<glm::vec4> raw;  // (position, pdfArea), (normal, emitter)
};
// Samples as NEE draws them for a shading point at `from` (a cube: only the faces it sees).
EmitterSamples Sample(const GpuSceneData& scene, uint32_t count, glm::vec3 from,
                      uint32_t lightSampling = gpu::kLightSamplingArea);
// For rays from `origin`: (EmitterAreaPdf at the nearest emitter hit, t, |cos|, emitter) and
// the selection probability, as the megakernel computes them for MIS.
std::vector<glm::vec4> Hits(const GpuSceneData& scene, glm::vec3 origin,
                            const std::vector<glm::vec4>& dirs,
                            uint32_t lightSampling = gpu::kLightSamplingArea);

// The MIS density per solid angle of entry k of Hits (selection x EmitterAreaPdf x t^2 / cos at
// the nearest emitter hit; 0 for a direction that misses every emitter).
double MisDensity(const std::vector<glm::vec4>& hits, size_t k);

struct Integral {
    double value = 0.0, standardError = 0.0;
};
// The MIS density integrated over a domain of `solidAngle` steradians that `dirs` cover
// uniformly (their mean times solidAngle) and its Monte Carlo standard error: 1 where NEE
// samples only directions of the domain.
Integral MisDensityIntegral(const GpuSceneData& scene, glm::vec3 from,
                            const std::vector<glm::vec4>& dirs, double solidAngle,
                            uint32_t lightSampling = gpu::kLightSamplingArea);

struct Affine {
    glm::dmat3 linear;  // object -> world
    glm::dvec3 offset;
    glm::dmat3 inverse;
};
Affine ShapeTransform(const gpu::GpuShape& s);
// World area per canonical area at object normal n: |det M| |M^-T n| (Nanson), in double.
double Jacobian(const Affine& a, glm::dvec3 n);

// nPhi x nCos directions over the sphere, one uniform in each cell of (phi, cos theta).
std::vector<glm::vec4> StratifiedDirections(int nPhi, int nCos, unsigned seed);

// Points NEE draws on a box for a shading point at `from` (GPU world), in the domain of its
// faces: uniform by area over the faces `from` sees (all six from inside), none elsewhere,
// and the density the MIS side reports at each point (rays from `from`) must agree. `objects`:
// the box's OBJECT block (default OneShape("cube")).
void ExpectBoxArea(glm::vec3 from, const char* where,
                   uint32_t lightSampling = gpu::kLightSamplingArea,
                   const std::string& objects = "");
// Solid-angle density from a point inside the emitter, where each direction meets the
// surface once, or outside a box, where the directions to its visible faces meet them once
// and NEE samples no other face: SampleEmitter's directions against sel * EmitterAreaPdf *
// t^2 / cos, the megakernel's MIS density at a BSDF-sampled hit (0 for directions that miss).
void ExpectSolidAngle(const std::string& type, glm::vec3 pointInFile, bool inside,
                      uint32_t lightSampling = gpu::kLightSamplingArea,
                      const std::string& objects = "");

}  // namespace aperture::validation::emitter_testing
