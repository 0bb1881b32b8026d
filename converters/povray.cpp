#include "converters/povray.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "converters/povray_lights.h"
#include "converters/scene_mapping.h"
#include "tracer/scene/gltf_loader.h"
#include "tracer/scene/obj_loader.h"
#include "tracer/scene/scene_checks.h"

namespace aperture {

namespace {

std::string Rgb(glm::vec3 c) {
    return "rgb " + PovVec(c);
}

// POV-Ray's `matrix` takes the images of the x, y, z axes and the translation, row after row
// (x' = m00 x + m10 y + m20 z + m30): glm's columns.
std::string PovMatrix(const glm::mat4& m) {
    std::ostringstream out;
    out << "matrix <";
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 3; ++r)
            out << Num(m[c][r]) << (c == 3 && r == 2 ? ">" : ", ");
    }
    return out.str();
}

std::string Shape(const Object& obj, NoteList& notes) {
    switch (obj.type) {
        case ShapeType::Cube:
            return "box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5>";
        case ShapeType::Sphere:
            return "sphere { <0, 0, 0>, 0.5";
        case ShapeType::Mesh:
            break;
    }
    // The tracer's own OBJ loader (ear-clipped n-gons, `vn` normals), so POV-Ray gets the
    // triangles Aperture renders, under the object's matrix; its warnings become notes.
    std::vector<std::string> warnings;
    const TriangleMesh mesh = LoadMeshFile(obj.meshPath, &warnings);
    for (const std::string& w : warnings)
        notes.Add(w);
    bool smooth = mesh.HasNormals();
    for (size_t i = 0; smooth && i < mesh.triangles.size(); ++i)
        smooth = mesh.TriangleHasNormals(i);
    notes.Add(
        smooth
            ? "OBJ meshes: the file's triangles and vn normals (smooth shading, as the tracer), "
              "under the object's matrix"
            : "OBJ meshes: the file's triangles, flat-shaded where a face has no vn normals "
              "(POV-Ray's mesh2 takes normals for all faces or none), under the object's matrix");
    std::ostringstream out;
    out << "mesh2 {\n  vertex_vectors { " << mesh.positions.size();
    for (const glm::vec3& p : mesh.positions)
        out << ", " << PovVec(p);
    if (smooth) {
        out << " }\n  normal_vectors { " << mesh.normals.size();
        for (const glm::vec3& n : mesh.normals)
            out << ", " << PovVec(n);
    }
    out << " }\n  face_indices { " << mesh.triangles.size();
    for (const glm::uvec3& t : mesh.triangles)
        out << ", <" << t.x << ", " << t.y << ", " << t.z << ">";
    if (smooth) {
        out << " }\n  normal_indices { " << mesh.triangleNormals.size();
        for (const glm::ivec3& t : mesh.triangleNormals)
            out << ", <" << t.x << ", " << t.y << ", " << t.z << ">";
    }
    out << " }\n";
    return out.str();
}

// Texture (and interior) of a non-emitting material: POV-Ray layers add, so the mixture maps
// term by term: diffuse pR * kd, reflection pM * SPECRGB + pG * Fresnel, transmission pG (1 - F).
std::string Surface(const MappedMaterial& m, NoteList& notes) {
    std::ostringstream out;
    const float transmit = m.pGlass;
    // POV-Ray scales diffuse by the pigment's opacity (1 - transmit); undo it.
    const glm::vec3 pigment =
        transmit < 1.0f ? m.pRemainder * m.diffuse / (1.0f - transmit) : glm::vec3(0.0f);
    out << "  texture {\n    pigment { rgbt <" << Num(pigment.r) << ", " << Num(pigment.g) << ", "
        << Num(pigment.b) << ", " << Num(transmit) << "> }\n"
        << "    finish { ambient 0 emission 0 diffuse 1 brilliance 1 specular 0";
    if (m.phongExponent > 0.0f && m.pRemainder > 0.0f) {
        // POV-Ray's phong is pigment-independent, from light_sources only, and lacks the
        // tracer's cos(theta_i) and normalisation; amount (n+2)/2 * albedo matches the peak.
        const float albedo = 0.2126f * m.phong.r + 0.7152f * m.phong.g + 0.0722f * m.phong.b;
        out << " phong " << Num(m.pRemainder * albedo * (m.phongExponent + 2.0f) / 2.0f)
            << " phong_size " << Num(m.phongExponent);
        notes.Add(
            "Phong lobe (SPECEX): POV phong highlight of the same exponent, amount (n+2)/2 * "
            "albedo, from light_sources only, grey");
    } else {
        out << " phong 0";
    }
    const glm::vec3 mirror = m.pMirror * m.mirrorTint;
    if (m.pGlass > 0.0f) {
        // reflection {min, max fresnel on} = min + (max - min) * F.
        out << "\n      reflection { " << Rgb(mirror) << ", " << Rgb(mirror + glm::vec3(m.pGlass))
            << " fresnel on } conserve_energy";
        if (m.pGlass < 1.0f) {
            notes.Add(
                "glass mixed with other lobes: POV conserve_energy scales transmission by 1 - (pM "
                "SPECRGB + pG F), not pG (1 - F)");
        }
    } else if (m.pMirror > 0.0f) {
        out << "\n      reflection { " << Rgb(mirror) << " }";
    }
    out << " }\n  }\n";
    if (m.pGlass > 0.0f) {
        notes.Add(
            "shadow rays through glass: POV-Ray filters them in a straight line, the tracer's are "
            "blocked (caustics come only from paths)");
        out << "  interior { ior " << Num(m.ior);
        if (m.sigmaA != glm::vec3(0.0f) && m.sigmaS == 0.0f) {
            // fade_power >= 1000 is exact Beer-Lambert: exp(-(1 - fade_color) d / fade_distance).
            const float peak = std::max({m.sigmaA.r, m.sigmaA.g, m.sigmaA.b});
            out << " fade_distance " << Num(1.0f / peak) << " fade_power 1001 fade_color "
                << Rgb(glm::vec3(1.0f) - m.sigmaA / peak);
        } else if (m.sigmaS > 0.0f) {
            const glm::vec3 sigmaS(m.sigmaS);
            out << "\n    media { method 3 absorption " << Rgb(m.sigmaA) << " scattering { 1, "
                << Rgb(sigmaS) << " } }";
            notes.Add(
                "scattering media (SCATTER 1): POV media, single scattering from light_sources "
                "only (the tracer's random walk is multiple scattering)");
        }
        out << " }\n";
    }
    return out.str();
}

std::string EmitterSurface(const MappedMaterial& m) {
    return "  texture { pigment { rgb 1 } finish { ambient 0 diffuse 0 specular 0 phong 0 "
           "emission " +
           Rgb(m.emission) + " } }\n";
}

void WriteHeader(std::ostringstream& out, const Scene& scene, const ConvertOptions& o,
                 const MappedCamera& cam, const NoteList& notes) {
    out << "// POV-Ray 3.7 scene written by `aperture convert` from " << scene.path << ", frame "
        << o.frame << ", " << cam.width << "x" << cam.height << ", max depth " << o.maxDepth
        << ", mode " << (o.povMode == PovMode::Direct ? "direct" : "gi") << ", quality "
        << (o.povQuality == PovQuality::Preview ? "preview" : "reference") << ".\n"
        << "// Render: povray +W" << cam.width << " +H" << cam.height
        << " -A +FE +HR -D Work_Threads=N +I<this file>\n"
        << "// Right-handed scene in left-handed POV-Ray: the camera's right vector is\n"
        << "// cross(VIEW, UP) (POV's own would be cross(UP, VIEW)), so world -x stays on the "
           "left.\n";
    if (!notes.Notes().empty()) {
        out << "// Approximations (no exact POV-Ray counterpart):\n";
        for (const std::string& n : notes.Notes())
            out << "//   - " << n << "\n";
    }
    out << "#version 3.7;\n";
}

void WriteGlobals(std::ostringstream& out, const ConvertOptions& o, NoteList& notes) {
    // A path of N scattering events meets N + 1 surfaces: POV's trace levels.
    const int traceLevel = std::min<int>(256, int(o.maxDepth) + 1);
    out << "global_settings {\n  assumed_gamma 1.0\n  max_trace_level " << traceLevel
        << "\n  adc_bailout 0\n  ambient_light 0\n";
    if (o.povMode == PovMode::Gi && o.maxDepth >= 2) {
        // Direct light comes from the light_sources; each radiosity level adds one diffuse
        // bounce, so depth D keeps D - 1 levels (POV's maximum is 20).
        const int levels = std::min<int>(20, int(o.maxDepth) - 1);
        if (int(o.maxDepth) - 1 > 20)
            notes.Add("radiosity recursion_limit capped at 20 (max depth 21)");
        out << "  radiosity {\n    count " << o.radiosityCount << ", 20000\n    recursion_limit "
            << levels << "\n    error_bound " << Num(o.radiosityErrorBound)
            << "\n    low_error_factor 0.5\n    minimum_reuse 0.003\n"
               "    maximum_reuse 0.1\n    nearest_count 20, 10\n    pretrace_start 0.08\n"
               "    pretrace_end "
            << Num(o.radiosityPretraceEnd)
            << "\n    always_sample off\n    brightness 1.0\n"
               "    gray_threshold 0\n    max_sample -1\n    adc_bailout 1e-5\n  }\n";
        notes.Add(
            "indirect light by radiosity (irradiance caching): biased, no specular-to-diffuse "
            "paths (caustics)");
    }
    out << "}\nbackground { rgb 0 }\n";
}

void WriteCamera(std::ostringstream& out, const MappedCamera& cam, PovQuality quality,
                 NoteList& notes) {
    const CameraBasis& b = cam.basis;
    // Explicit vectors: ray = direction + x0 * right + y0 * up with x0, y0 in [-1/2, 1/2] at
    // pixel centres, the tracer's image plane at unit distance.
    out << "camera {\n  perspective\n  location " << PovVec(b.eye) << "\n  direction "
        << PovVec(b.forward) << "\n  right " << PovVec(b.right * (2.0f * b.tanHalfX)) << "\n  up "
        << PovVec(b.up * (2.0f * b.tanHalfY)) << "\n";
    if (cam.thinLens) {
        // POV-Ray's lens radius is aperture / 4 (scene-format notes section 5).
        // The preview stops the adaptive focal blur sooner (its noise is part of its bias).
        const int samples =
            int(std::clamp<int64_t>(cam.spp, 16, quality == PovQuality::Preview ? 64 : 1024));
        out << "  aperture " << Num(4.0f * cam.lensRadius) << "\n  blur_samples " << samples << ", "
            << samples << "\n  confidence 0.9999\n  variance 1e-7\n  focal_point "
            << PovVec(b.eye + b.forward * cam.focusDistance) << "\n";
        notes.Add(
            "depth of field: thin lens at the eye focused on the plane at DOF, radius matched on "
            "the axis, instead of the focal sphere and image-plane lens (nothing nearer than "
            "|VIEW| is clipped)");
    }
    out << "}\n";
}

}  // namespace

std::string ToPovray(const Scene& scene, const ConvertOptions& o) {
    const MappedCamera cam = MapCamera(scene, o);
    NoteList notes;
    // Not an approximation of the converter's, but where the renderers may differ all the same.
    for (const std::string& w : CoincidentObjectWarnings(scene, o.frame))
        notes.Add("coincident surfaces: " + w.substr(w.find("warning: ") + 9));
    std::ostringstream body;
    std::vector<PovOccluder> occluders;
    for (const Object& obj : scene.objects) {
        if (obj.type != ShapeType::Mesh && !scene.materials[obj.material].IsEmitter() &&
            MapMaterial(scene.materials[obj.material]).pGlass == 0.0f) {
            occluders.push_back({obj.type, glm::inverse(ObjectToWorld(obj.FrameAt(o.frame)))});
        }
    }
    WriteGlobals(body, o, notes);
    WriteCamera(body, cam, o.povQuality, notes);
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& obj = scene.objects[i];
        const Material& material = scene.materials[obj.material];
        const MappedMaterial m = MapMaterial(material);
        const glm::mat4 toWorld = ObjectToWorld(obj.FrameAt(o.frame));
        const std::string shape = Shape(obj, notes);
        body << "\n// OBJECT " << i << " (" << Where(obj.loc) << "), MATERIAL " << obj.material
             << "\n";
        if (!m.emitter) {
            body << shape << "\n" << Surface(m, notes) << "  " << PovMatrix(toWorld) << "\n}\n";
            continue;
        }
        if (obj.type == ShapeType::Mesh) {
            throw std::runtime_error(
                Where(obj.loc) +
                ": error: emissive OBJ meshes have no POV-Ray light equivalent yet");
        }
        // The emitter's look (radiance Le for camera and mirror rays); its light on other
        // surfaces comes from the light_source equivalent, so it must not shadow that light.
        body << shape << "\n"
             << EmitterSurface(m) << "  " << PovMatrix(toWorld) << "\n  no_shadow"
             << (o.povMode == PovMode::Gi ? " no_radiosity" : "") << "\n}\n";
        if (o.povMode == PovMode::Gi) {
            // What radiosity rays see in the emitter's place: black, as the tracer's NEE
            // already counts its light (no double counting, and nothing behind shows through).
            body
                << shape
                << "\n  texture { pigment { rgb 0 } finish { ambient 0 diffuse 0 emission 0 } }\n  "
                << PovMatrix(toWorld) << "\n  no_image no_reflection no_shadow\n}\n";
        }
        body << PovLightEquivalent(obj.type, toWorld, m.emission, o.lightSamples, occluders, notes,
                                   o.povQuality);
    }
    for (const Object& obj : scene.objects) {
        if (scene.materials[obj.material].IsEmitter()) {
            notes.Add("emitters do not shadow the light_sources standing in for other emitters");
            break;
        }
    }
    std::ostringstream out;
    WriteHeader(out, scene, o, cam, notes);
    out << body.str();
    return out.str();
}

}  // namespace aperture
