#include "converters/mitsuba.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>

#include "converters/scene_mapping.h"

namespace aperture {

namespace {

std::string Triple(glm::vec3 v) {
    return Num(v.x) + ", " + Num(v.y) + ", " + Num(v.z);
}

std::string RgbParam(const std::string& name, glm::vec3 v, const std::string& indent) {
    return indent + "<rgb name=\"" + name + "\" value=\"" + Triple(v) + "\"/>\n";
}

std::string FloatParam(const std::string& name, double v, const std::string& indent) {
    return indent + "<float name=\"" + name + "\" value=\"" + Num(v) + "\"/>\n";
}

// <matrix> is row-major; glm is column-major.
std::string MatrixTransform(const glm::mat4& m, const std::string& indent) {
    std::ostringstream out;
    out << indent << "<transform name=\"to_world\">\n" << indent << "    <matrix value=\"";
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c)
            out << Num(m[c][r]) << (r == 3 && c == 3 ? "" : " ");
    }
    out << "\"/>\n" << indent << "</transform>\n";
    return out.str();
}

// The tracer's surfaces are two-sided (the shading normal faces the incoming ray); Mitsuba's
// diffuse and conductor are black from behind, hence twosided around them.
std::string TwoSided(const std::string& inner, const std::string& indent) {
    return indent + "<bsdf type=\"twosided\">\n" + inner + indent + "</bsdf>\n";
}

std::string Remainder(const MappedMaterial& m, const std::string& in, NoteList& notes) {
    const std::string in2 = in + "    ", in3 = in2 + "    ";
    if (m.phongExponent <= 0.0f || m.phong == glm::vec3(0.0f)) {
        return TwoSided(in2 + "<bsdf type=\"diffuse\">\n" +
                            RgbParam("reflectance", m.diffuse, in3) + in2 + "</bsdf>\n",
                        in);
    }
    // Mitsuba 3 has no Phong: a Beckmann conductor of the matching roughness (Walter et al.
    // 2007: alpha = sqrt(2 / (n + 2))), blended with the diffuse part by the tracer's lobe
    // probability so each part keeps its albedo.
    notes.Add(
        "Phong lobe (SPECEX): Beckmann roughconductor with alpha = sqrt(2 / (n + 2)), blended with "
        "the diffuse part");
    const float w = std::clamp(m.pPhong, 1e-3f, 1.0f - 1e-3f);
    const glm::vec3 kd = glm::min(m.diffuse / (1.0f - w), glm::vec3(1.0f));
    const glm::vec3 ks = glm::min(m.phong / w, glm::vec3(1.0f));
    const std::string in4 = in3 + "    ";
    std::string s = in + "<bsdf type=\"blendbsdf\">\n" + FloatParam("weight", w, in2);
    s += TwoSided(
        in3 + "<bsdf type=\"diffuse\">\n" + RgbParam("reflectance", kd, in4) + in3 + "</bsdf>\n",
        in2);
    s += TwoSided(in3 + "<bsdf type=\"roughconductor\">\n" + in4 +
                      "<string name=\"material\" value=\"none\"/>\n" + in4 +
                      "<string name=\"distribution\" value=\"beckmann\"/>\n" +
                      FloatParam("alpha", std::sqrt(2.0 / (m.phongExponent + 2.0)), in4) +
                      RgbParam("specular_reflectance", ks, in4) + in3 + "</bsdf>\n",
                  in2);
    return s + in + "</bsdf>\n";
}

std::string Mirror(const MappedMaterial& m, const std::string& in) {
    const std::string in2 = in + "    ", in3 = in2 + "    ";
    return TwoSided(in2 + "<bsdf type=\"conductor\">\n" + in3 +
                        "<string name=\"material\" value=\"none\"/>\n" +
                        RgbParam("specular_reflectance", m.mirrorTint, in3) + in2 + "</bsdf>\n",
                    in);
}

std::string Glass(const MappedMaterial& m, const std::string& in) {
    const std::string in2 = in + "    ";
    return in + "<bsdf type=\"dielectric\">\n" + FloatParam("int_ior", m.ior, in2) +
           FloatParam("ext_ior", 1.0, in2) + in + "</bsdf>\n";
}

// blendbsdf computes (1 - weight) * first + weight * second.
std::string Blend(double weight, const std::string& first, const std::string& second,
                  const std::string& in) {
    return in + "<bsdf type=\"blendbsdf\">\n" + FloatParam("weight", weight, in + "    ") + first +
           second + in + "</bsdf>\n";
}

// The tracer's per-event choice is the linear mixture pM mirror + pG glass + pR remainder:
// nested blends with conditional weights reproduce it exactly.
std::string MaterialBsdf(const MappedMaterial& m, int id, NoteList& notes) {
    const std::string in = "    ", deeper = in + "    ";
    std::string bsdf;
    if (m.emitter) {
        // The tracer's emitters do not reflect.
        bsdf = in + "<bsdf type=\"diffuse\">\n" + RgbParam("reflectance", glm::vec3(0.0f), deeper) +
               in + "</bsdf>\n";
    } else {
        const float nonMirror = m.pGlass + m.pRemainder;
        const std::string restIn = m.pMirror > 0.0f && nonMirror > 0.0f ? deeper : in;
        std::string rest;
        if (m.pGlass <= 0.0f) {
            rest = Remainder(m, restIn, notes);
        } else if (m.pRemainder <= 0.0f) {
            rest = Glass(m, restIn);
        } else {
            rest = Blend(m.pGlass / nonMirror, Remainder(m, restIn + "    ", notes),
                         Glass(m, restIn + "    "), restIn);
        }
        if (m.pMirror <= 0.0f) {
            bsdf = rest;
        } else if (nonMirror <= 0.0f) {
            bsdf = Mirror(m, in);
        } else {
            bsdf = Blend(m.pMirror, rest, Mirror(m, deeper), in);
        }
    }
    return bsdf.insert(bsdf.find('>'), " id=\"mat" + std::to_string(id) + "\"");
}

std::string ShapeXml(const Scene& scene, const Object& obj, const glm::mat4& toWorld,
                     const MappedMaterial& m, int mediumId, NoteList& notes) {
    const std::string in = "        ";
    std::ostringstream out;
    out << "    <!-- OBJECT from " << Where(obj.loc) << " -->\n";
    if (obj.type == ShapeType::Cube) {
        // Mitsuba's cube spans [-1, 1]^3, the format's [-0.5, 0.5]^3.
        out << "    <shape type=\"cube\">\n"
            << MatrixTransform(glm::scale(toWorld, glm::vec3(0.5f)), in);
    } else if (obj.type == ShapeType::Sphere) {
        const glm::mat3 l(toWorld);
        const glm::vec3 axes(glm::length(l[0]), glm::length(l[1]), glm::length(l[2]));
        const float lo = std::min({axes.x, axes.y, axes.z}),
                    hi = std::max({axes.x, axes.y, axes.z});
        const bool orthogonal = std::abs(glm::dot(l[0], l[1])) + std::abs(glm::dot(l[0], l[2])) +
                                    std::abs(glm::dot(l[1], l[2])) <=
                                1e-5f * hi * hi;
        out << "    <shape type=\"sphere\">\n";
        if (hi <= 1.0001f * lo && orthogonal) {
            out << FloatParam("radius", 0.5, in) << MatrixTransform(toWorld, in);
        } else {
            // Mitsuba's sphere allows no non-uniform scale: a sphere of the same volume.
            notes.Add(
                "ellipsoids (non-uniform sphere SCALE): spheres of the same volume, Mitsuba's "
                "sphere takes no non-uniform scale");
            out << in << "<point name=\"center\" value=\"" << Triple(glm::vec3(toWorld[3]))
                << "\"/>\n"
                << FloatParam("radius", 0.5 * std::cbrt(std::abs(glm::determinant(l))), in);
        }
    } else {
        notes.Add(
            "OBJ meshes: Mitsuba's obj plugin reads the file (flat face normals) under the "
            "object's matrix");
        const std::string file =
            std::filesystem::absolute(obj.meshPath).lexically_normal().generic_string();
        out << "    <shape type=\"obj\">\n"
            << in << "<string name=\"filename\" value=\"" << file << "\"/>\n"
            << in << "<boolean name=\"face_normals\" value=\"true\"/>\n"
            << MatrixTransform(toWorld, in);
    }
    out << in << "<ref id=\"mat" << obj.material << "\"/>\n";
    if (m.emitter) {
        out << in << "<emitter type=\"area\">\n"
            << RgbParam("radiance", m.emission, in + "    ") << in << "</emitter>\n";
    }
    if (mediumId >= 0)
        out << in << "<ref name=\"interior\" id=\"medium" << mediumId << "\"/>\n";
    out << "    </shape>\n";
    (void)scene;
    return out.str();
}

}  // namespace

std::string ToMitsuba(const Scene& scene, const ConvertOptions& o) {
    const MappedCamera cam = MapCamera(scene, o);
    NoteList notes;
    std::ostringstream body;

    std::vector<MappedMaterial> materials;
    bool anyMedium = false, anyEmitter = false;
    for (const Material& mat : scene.materials) {
        materials.push_back(MapMaterial(mat));
        anyMedium = anyMedium || materials.back().HasMedium();
    }
    for (size_t i = 0; i < materials.size(); ++i)
        body << MaterialBsdf(materials[i], int(i), notes);
    for (size_t i = 0; i < materials.size(); ++i) {
        const MappedMaterial& m = materials[i];
        if (!m.HasMedium())
            continue;
        const glm::vec3 sigmaT = m.sigmaA + glm::vec3(m.sigmaS);
        const glm::vec3 albedo = glm::vec3(m.sigmaS) / glm::max(sigmaT, glm::vec3(1e-30f));
        body << "    <medium type=\"homogeneous\" id=\"medium" << i << "\">\n"
             << RgbParam("sigma_t", sigmaT, "        ") << RgbParam("albedo", albedo, "        ")
             << FloatParam("scale", 1.0, "        ") << "    </medium>\n";
    }
    for (const Object& obj : scene.objects) {
        const MappedMaterial& m = materials[obj.material];
        anyEmitter = anyEmitter || m.emitter;
        body << ShapeXml(scene, obj, ObjectToWorld(obj.FrameAt(o.frame)), m,
                         m.HasMedium() ? obj.material : -1, notes);
    }
    if (anyEmitter)
        notes.Add("area emitters shine from the front (outward) side only; the tracer's from both");

    const CameraBasis& b = cam.basis;
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
        << "<!-- Mitsuba 3 scene written by `aperture convert` from " << scene.path << ", frame "
        << o.frame << ", " << cam.width << "x" << cam.height << ", " << cam.spp
        << " spp, max depth " << o.maxDepth << " (Mitsuba max_depth " << o.maxDepth + 1 << ").\n";
    if (cam.thinLens) {
        notes.Add(
            "depth of field: thin lens at the eye focused on the plane at DOF, radius matched on "
            "the axis, instead of the focal sphere and image-plane lens");
    }
    if (!notes.Notes().empty()) {
        out << "     Approximations (no exact Mitsuba 3 counterpart):\n";
        for (const std::string& n : notes.Notes())
            out << "       - " << n << "\n";
    }
    out << "-->\n<scene version=\"3.0.0\">\n"
        << "    <integrator type=\"" << (anyMedium ? "volpath" : "path") << "\">\n"
        << "        <integer name=\"max_depth\" value=\"" << o.maxDepth + 1
        << "\"/>\n    </integrator>\n"
        << "    <sensor type=\"" << (cam.thinLens ? "thinlens" : "perspective") << "\">\n"
        << "        <string name=\"fov_axis\" value=\"y\"/>\n"
        << FloatParam("fov", 2.0 * double(scene.camera.fovyDeg), "        ");
    if (cam.thinLens) {
        out << FloatParam("aperture_radius", cam.lensRadius, "        ")
            << FloatParam("focus_distance", cam.focusDistance, "        ");
    }
    out << "        <transform name=\"to_world\">\n            <lookat origin=\"" << Triple(b.eye)
        << "\" target=\"" << Triple(b.eye + b.forward) << "\" up=\"" << Triple(b.up)
        << "\"/>\n        </transform>\n"
        << "        <sampler type=\"independent\">\n            <integer name=\"sample_count\" "
           "value=\""
        << cam.spp << "\"/>\n        </sampler>\n        <film type=\"hdrfilm\">\n"
        << "            <integer name=\"width\" value=\"" << cam.width << "\"/>\n"
        << "            <integer name=\"height\" value=\"" << cam.height << "\"/>\n"
        << "            <string name=\"pixel_format\" value=\"rgb\"/>\n"
        << "            <rfilter type=\"box\"/>\n        </film>\n    </sensor>\n"
        << body.str() << "</scene>\n";
    return out.str();
}

}  // namespace aperture
