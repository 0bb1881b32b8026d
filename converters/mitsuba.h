// Scene -> Mitsuba 3 XML (scene version 3.0.0). Mapping and approximations: converters/README.md.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "converters/convert_options.h"
#include "tracer/scene/scene.h"

namespace aperture {

/// A file the XML refers to by a name relative to its own folder (Mitsuba resolves it there).
struct MitsubaSideFile {
    std::string name;
    std::string text;
};

struct MitsubaScene {
    std::string xml;
    std::vector<MitsubaSideFile> sideFiles;
};

/// The XML and the files to write beside it; `stem` prefixes their names ("out" for
/// out.xml: out.unit_sphere.obj). Ellipsoids become a tessellated unit sphere under the
/// object's matrix (Mitsuba's sphere takes no non-uniform scale).
MitsubaScene ToMitsubaScene(const Scene& scene, const ConvertOptions& options,
                            const std::string& stem);

/// The diffuse + Phong remainder as blendbsdf((1 - weight) diffuse + weight rough conductor):
/// the weight that keeps both reflectances within [0, 1]; lostEnergy > 0 where none exists.
struct PhongSplit {
    float weight = 0.5f;
    glm::vec3 diffuse{0.0f}, specular{0.0f};
    float lostEnergy = 0.0f;  // largest channel's albedo lost to clamping
};
PhongSplit SplitPhongRemainder(glm::vec3 kd, glm::vec3 ks);

/// Mitsuba 3 XML for camera frame options.frame (options.povMode is not used). Throws
/// std::runtime_error for a frame out of range.
/// The XML alone (side files named with stem "scene"; for tests).
std::string ToMitsuba(const Scene& scene, const ConvertOptions& options);

}  // namespace aperture
