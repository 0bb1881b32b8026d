// Host-side scene model: what the 2014 CIS 565 scene format describes, after parsing.
// Semantics are pinned in README.md ("Scene format"): ROTAT in degrees, object matrix
// T * Rx * Ry * Rz * S, cube = [-0.5, 0.5]^3, sphere = radius 0.5, FOVY = vertical half-angle.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace aperture {

/// A position in an input file, 1-based line and column, for diagnostics.
struct SourceLoc {
    std::string file;
    int line = 0;
    int column = 0;
};

/// One MATERIAL block, values exactly as written in the file.
struct Material {
    glm::vec3 rgb{0.0f};        // diffuse albedo; emission colour
    float specExponent = 0.0f;  // SPECEX (or SPECX): Phong exponent, 0 = no glossy lobe
    glm::vec3 specRgb{0.0f};    // tint of the mirror and Phong lobes
    float refl = 0.0f;          // probability of mirror reflection
    float refr = 0.0f;          // probability of the Fresnel dielectric
    float ior = 0.0f;           // REFRIOR
    float scatter = 0.0f;       // SCATTER: 1 = scattering medium inside
    glm::vec3 absCoeff{0.0f};   // ABSCOEFF: sigma_a per world unit, per channel
    float rsctCoeff = 0.0f;     // RSCTCOEFF: sigma_s per world unit
    float emittance = 0.0f;     // EMITTANCE: radiance = rgb * emittance
    SourceLoc loc;              // the MATERIAL header line

    bool IsEmitter() const { return emittance > 0.0f; }
};

/// One camera keyframe. dof and aperture are 0 when absent (pinhole).
struct CameraFrame {
    glm::vec3 eye{0.0f};
    glm::vec3 view{0.0f, 0.0f, -1.0f};  // direction; its length places the image plane
    glm::vec3 up{0.0f, 1.0f, 0.0f};     // need not be orthogonal to view
    float dof = 0.0f;                   // DOF: radius of the focal sphere around the eye
    float aperture = 0.0f;              // APERATURE: in the format author's units
    SourceLoc loc;                      // the "frame N" line
};

struct Camera {
    int width = 0;                    // RES
    int height = 0;                   // RES
    float fovyDeg = 0.0f;             // FOVY: vertical HALF-angle in degrees
    int iterations = 0;               // ITERATIONS: samples per pixel per frame
    std::string file;                 // FILE, as written (e.g. "test.bmp")
    int maxDepth = 0;                 // DEPTH (2015 on): bounces per path, which is
                                      // Aperture's --max-depth; 0 = not given
    std::vector<CameraFrame> frames;  // at least one
    SourceLoc loc;
};

enum class ShapeType { Cube, Sphere, Mesh };

/// One object keyframe.
struct ObjectFrame {
    glm::vec3 translate{0.0f};
    glm::vec3 rotateDeg{0.0f};
    glm::vec3 scale{1.0f};
};

struct Object {
    ShapeType type = ShapeType::Cube;
    std::string meshPath;  // resolved path of the OBJ or glTF file, Mesh only
    int material = 0;
    std::vector<ObjectFrame> frames;  // at least one
    SourceLoc loc;                    // the OBJECT header line

    /// Keyframe for camera frame `frame`; objects with fewer frames hold their last one.
    const ObjectFrame& FrameAt(int frame) const {
        return frames[frame < int(frames.size()) ? frame : int(frames.size()) - 1];
    }
};

struct Scene {
    std::string path;  // the scene file as given
    std::vector<Material> materials;
    Camera camera;
    std::vector<Object> objects;
    std::vector<std::string> warnings;  // "FILE:LINE:COL: warning: ..." already formatted; each
                                        // kind once, then "note:" lines counting the repeats
    int repeatedWarnings = 0;           // repeats not in `warnings` (counted in its notes)
    std::vector<std::string> notes;     // "FILE: note: ...": the edition read and why, where
                                        // meshes were found, which other spellings were read
};

/// sin and cos of an angle in degrees; exactly 0 and +-1 at multiples of 90 degrees.
glm::dvec2 SinCosDegrees(double deg);

/// Rx * Ry * Rz (angles in degrees), exact at quarter turns.
glm::dmat4 RotationXyzDegrees(const glm::dvec3& deg);

/// Object-to-world matrix T * Rx * Ry * Rz * S (angles in degrees), in double, with `origin`
/// subtracted from the translation (so a scene far from the origin loses no precision before
/// it reaches float).
glm::dmat4 ObjectToWorldExact(const ObjectFrame& frame, const glm::dvec3& origin);

/// ObjectToWorldExact about the world origin, in float.
glm::mat4 ObjectToWorld(const ObjectFrame& frame);

}  // namespace aperture
