#include "converters/mitsuba.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>

#include "converters/mitsuba_integrator.h"
#include "converters/mitsuba_meshes.h"
#include "converters/scene_mapping.h"
#include "tracer/scene/gltf_loader.h"
#include "tracer/scene/scene_checks.h"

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

}  // namespace

// blendbsdf's weight only has to keep both reflectances <= 1 (the sum is what the tracer
// renders, whatever its lobe probability): w = max(ks) / (max(ks) + max(kd)) does whenever
// max(kd) + max(ks) <= 1, which the tracer's energy scaling ensures channel by channel.
PhongSplit SplitPhongRemainder(glm::vec3 kd, glm::vec3 ks) {
    const float dMax = std::max({kd.r, kd.g, kd.b}), sMax = std::max({ks.r, ks.g, ks.b});
    PhongSplit split;
    split.weight =
        sMax + dMax > 0.0f ? std::clamp(sMax / (sMax + dMax), 1e-6f, 1.0f - 1e-6f) : 0.5f;
    const glm::vec3 d = kd / (1.0f - split.weight), sp = ks / split.weight;
    split.diffuse = glm::min(d, glm::vec3(1.0f));
    split.specular = glm::min(sp, glm::vec3(1.0f));
    const glm::vec3 lost =
        (d - split.diffuse) * (1.0f - split.weight) + (sp - split.specular) * split.weight;
    split.lostEnergy = std::max({lost.r, lost.g, lost.b});
    return split;
}

namespace {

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
    const PhongSplit split = SplitPhongRemainder(m.diffuse, m.phong);
    if (split.lostEnergy > 0.0f) {
        notes.Add(
            "diffuse + Phong albedo above 1 in some channel (maxima of different "
            "channels): reflectances clamped, energy lost");
    }
    const float w = split.weight;
    const glm::vec3 kd = split.diffuse, ks = split.specular;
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

// Mitsuba 3.9.1's blendbsdf of a smooth lobe (diffuse, rough) and a delta conductor picks the
// conductor too rarely: diffuse + mirror at weight 0.3 renders 0.174 / 0.827 where it must be
// 0.3 / 0.7, while two diffuse lobes, two mirrors, or diffuse + a rough conductor come out
// right (docs/validation.md). Beside a smooth lobe the mirror is therefore a rough conductor
// of alpha kBlendedMirrorAlpha, a mirror to 1e-4 rad (0.006 degrees, far below a pixel).
constexpr double kBlendedMirrorAlpha = 1e-4;

std::string Mirror(const MappedMaterial& m, const std::string& in, bool besideSmoothLobe) {
    const std::string in2 = in + "    ", in3 = in2 + "    ";
    const std::string type = besideSmoothLobe ? "roughconductor" : "conductor";
    return TwoSided(in2 + "<bsdf type=\"" + type + "\">\n" + in3 +
                        "<string name=\"material\" value=\"none\"/>\n" +
                        (besideSmoothLobe ? FloatParam("alpha", kBlendedMirrorAlpha, in3) : "") +
                        RgbParam("specular_reflectance", m.mirrorTint, in3) + in2 + "</bsdf>\n",
                    in);
}

// The same blend fault with a delta dielectric beside a smooth lobe (diffuse + glass of IOR 1.5
// at weight 0.3: Fresnel red 0.0006 where it must be 0.012), so there the glass is a
// roughdielectric of the same alpha; that plugin rejects equal indices, so an index-matched
// glass gets 1 + 1e-4 (reflectance 2.5e-9, bending 1e-4 rad at grazing incidence).
std::string Glass(const MappedMaterial& m, const std::string& in, bool besideSmoothLobe) {
    const std::string in2 = in + "    ";
    if (besideSmoothLobe) {
        return in + "<bsdf type=\"roughdielectric\">\n" +
               FloatParam("alpha", kBlendedMirrorAlpha, in2) +
               FloatParam("int_ior", std::max(double(m.ior), 1.0001), in2) +
               FloatParam("ext_ior", 1.0, in2) + in + "</bsdf>\n";
    }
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
            rest = Glass(m, restIn, false);
        } else {
            rest = Blend(m.pGlass / nonMirror, Remainder(m, restIn + "    ", notes),
                         Glass(m, restIn + "    ", true), restIn);
        }
        const bool mirrorBesideSmooth = m.pMirror > 0.0f && m.pRemainder > 0.0f;
        if (mirrorBesideSmooth || (m.pGlass > 0.0f && m.pRemainder > 0.0f)) {
            notes.Add(
                "mirror or glass + diffuse/Phong mixture (REFL or REFR with a remainder): the "
                "mirror is a roughconductor, the glass a roughdielectric, of alpha 1e-4 (an "
                "index-matched glass of IOR 1.0001), since Mitsuba's blendbsdf of a delta lobe "
                "and a smooth one is biased (scenes/validation/branch_choice.txt at depth 1: red "
                "0.205 with the delta mirror, 0.300 with alpha 1e-4, closed form 0.3)");
        }
        if (m.pMirror <= 0.0f) {
            bsdf = rest;
        } else if (nonMirror <= 0.0f) {
            bsdf = Mirror(m, in, false);
        } else {
            bsdf = Blend(m.pMirror, rest, Mirror(m, deeper, mirrorBesideSmooth), in);
        }
    }
    return bsdf.insert(bsdf.find('>'), " id=\"mat" + std::to_string(id) + "\"");
}

bool ObjHasVertexNormals(const std::string& path) {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("vn ", 0) == 0 || line.rfind("vn\t", 0) == 0)
            return true;
    }
    return false;
}

// What the shapes share: the side files' names and the side files written so far.
struct ShapeContext {
    std::string stem;
    glm::vec3 rayStart{0.0f};  // where camera rays start (the eye, or the lens's image plane)
    bool usesSphereMesh = false;
    std::vector<MitsubaSideFile> meshFiles;
};

std::string ObjShape(const std::string& file, bool faceNormals, const glm::mat4& toWorld) {
    const std::string in = "        ";
    return "    <shape type=\"obj\">\n" + in + "<string name=\"filename\" value=\"" + file +
           "\"/>\n" + in + "<boolean name=\"face_normals\" value=\"" +
           (faceNormals ? "true" : "false") + "\"/>\n" + MatrixTransform(toWorld, in);
}

std::string AreaEmitter(const MappedMaterial& m, const std::string& in) {
    return in + "<emitter type=\"area\">\n" + RgbParam("radiance", m.emission, in + "    ") + in +
           "</emitter>\n";
}

// A mesh's opening <shape> (and, for an open emissive mesh, a whole second shape in `back`).
// Mitsuba's obj plugin takes an OBJ file as it is; a glTF mesh is written as one beside the
// XML. An emitter shines on both sides in the tracer, on the front in Mitsuba: a closed mesh
// needs only its outside (as for cubes and spheres), an open one its back faces as a second
// emitter just behind it.
std::string MeshShape(const Object& obj, int index, const glm::mat4& toWorld,
                      const MappedMaterial& m, ShapeContext& ctx, NoteList& notes,
                      std::string* back) {
    const bool emitter = m.emitter;
    const bool isObj = std::filesystem::path(obj.meshPath).extension() == ".obj";
    notes.Add(
        "OBJ meshes: Mitsuba's obj plugin reads the file under the object's matrix (its vn "
        "normals where it has them, else flat; faces with only some corners' vn differ)");
    std::string file = std::filesystem::absolute(obj.meshPath).lexically_normal().generic_string();
    if (isObj && !emitter) {
        // The tracer shades with the file's vertex normals where it has them (every corner),
        // else with the geometric normal; Mitsuba without face_normals would invent smooth ones.
        return ObjShape(file, !ObjHasVertexNormals(obj.meshPath), toWorld);
    }
    std::vector<std::string> warnings;
    const TriangleMesh mesh = LoadMeshFile(obj.meshPath, &warnings);
    const std::string stem = ctx.stem + ".mesh" + std::to_string(index);
    if (!isObj) {
        file = stem + ".obj";
        ctx.meshFiles.push_back(
            {file, MeshToObjText(mesh, "OBJECT from " + Where(obj.loc) + ": " + obj.meshPath)});
    }
    if (!emitter)
        return ObjShape(file, !mesh.HasNormals(), toWorld);
    // The emitter's BSDF is black, so its normals decide only the side it shines on: the
    // geometric ones, as the tracer's triangle test.
    std::string shape = ObjShape(file, true, toWorld);
    const MeshClosure closure = AnalyzeClosure(mesh);
    if (closure.closed) {
        if (!closure.outward)
            shape += "        <boolean name=\"flip_normals\" value=\"true\"/>\n";
        notes.Add(
            "closed emissive meshes shine outward only (exact unless the camera is inside one)");
        return shape;
    }
    const std::string backFile = stem + ".back.obj";
    ctx.meshFiles.push_back(
        {backFile, MeshToObjText(OffsetBackFaces(mesh, BackFaceOffset(mesh)),
                                 "back faces of OBJECT from " + Where(obj.loc) +
                                     ", 1e-4 of its size behind it: its emission to the back")});
    notes.Add(
        "open emissive meshes: the back faces are a second emitter 1e-4 of the mesh's size "
        "behind it (" +
        backFile + ")");
    *back = "    <!-- back faces of OBJECT from " + Where(obj.loc) + " -->\n" +
            ObjShape(backFile, true, toWorld) + "        <ref id=\"mat" +
            std::to_string(obj.material) + "\"/>\n" + AreaEmitter(m, "        ") + "    </shape>\n";
    return shape;
}

std::string ShapeXml(const Object& obj, int index, const glm::mat4& toWorld,
                     const MappedMaterial& m, int mediumId, ShapeContext& ctx, NoteList& notes) {
    const std::string in = "        ";
    std::ostringstream out;
    std::string back;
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
        if (hi <= 1.0001f * lo && orthogonal) {
            out << "    <shape type=\"sphere\">\n"
                << FloatParam("radius", 0.5, in) << MatrixTransform(toWorld, in);
        } else {
            // Mitsuba's sphere takes no non-uniform scale (it warns and keeps one radius:
            // python/tests/test_mitsuba_xml.py), so an exact ellipsoid does not exist there:
            // a tessellated sphere under the object's matrix (Mitsuba transforms its normals
            // by the inverse transpose).
            const std::string sphereMesh = ctx.stem + ".unit_sphere.obj";
            notes.Add("ellipsoids (non-uniform sphere SCALE): a " +
                      std::to_string(kUnitSphereSegments) + "-segment tessellated sphere (" +
                      sphereMesh + ", smooth vertex normals) under the object's matrix");
            ctx.usesSphereMesh = true;
            out << ObjShape(sphereMesh, false, toWorld);
        }
    } else {
        out << MeshShape(obj, index, toWorld, m, ctx, notes, &back);
    }
    out << in << "<ref id=\"mat" << obj.material << "\"/>\n";
    if (m.emitter && obj.type != ShapeType::Mesh) {
        // Mitsuba's area emitters shine on the outward side only, the tracer's on both. Exact
        // for a closed emitter all the same: every path that meets an emitter ends there (the
        // tracer's emitters do not reflect, and neither do the black ones written here), so a
        // path is inside one only if it starts there. An enclosure around the camera (a
        // furnace) shines inward instead. (A flipped copy just inside, for both sides, gained
        // nothing and leaked: Mitsuba's shadow rays stop 1e-3 of their length short, through
        // the 1e-4 gap: grazing_camera.txt came out 1.3% brighter, z 4.)
        const glm::vec3 q(glm::inverse(toWorld) * glm::vec4(ctx.rayStart, 1.0f));
        const bool inside = obj.type == ShapeType::Sphere
                                ? glm::dot(q, q) < 0.25f
                                : glm::all(glm::lessThan(glm::abs(q), glm::vec3(0.5f)));
        if (inside) {
            out << in << "<boolean name=\"flip_normals\" value=\"true\"/>\n";
            notes.Add("an emitter around the camera shines inward only (flip_normals)");
        }
    }
    if (m.emitter)
        out << AreaEmitter(m, in);
    if (mediumId >= 0)
        out << in << "<ref name=\"interior\" id=\"medium" << mediumId << "\"/>\n";
    out << "    </shape>\n" << back;
    return out.str();
}

}  // namespace

std::string ToMitsuba(const Scene& scene, const ConvertOptions& o) {
    return ToMitsubaScene(scene, o, "scene").xml;
}

MitsubaScene ToMitsubaScene(const Scene& scene, const ConvertOptions& o, const std::string& stem) {
    ShapeContext shapes{.stem = stem};
    const MappedCamera cam = MapCamera(scene, o);
    NoteList notes;
    // Not an approximation of the converter's, but where the renderers may differ all the same.
    for (const std::string& w : CoincidentObjectWarnings(scene, o.frame))
        notes.Add("coincident surfaces: " + w.substr(w.find("warning: ") + 9));
    std::ostringstream body;

    std::vector<MappedMaterial> materials;
    for (const Material& mat : scene.materials)
        materials.push_back(MapMaterial(mat));
    // Only the media of materials some object wears pick the integrator (the sample scene
    // defines an absorbing glass that no object uses).
    std::vector<bool> worn(materials.size(), false);
    for (const Object& obj : scene.objects)
        worn[obj.material] = true;
    std::vector<MappedMaterial> wornMedia;
    for (size_t i = 0; i < materials.size(); ++i) {
        if (worn[i] && materials[i].HasMedium())
            wornMedia.push_back(materials[i]);
    }
    const MitsubaIntegrator integrator = ChooseMitsubaIntegrator(wornMedia);
    NoteList unwornNotes;  // what materials no object wears would need: not this scene's
    for (size_t i = 0; i < materials.size(); ++i)
        body << MaterialBsdf(materials[i], int(i), worn[i] ? notes : unwornNotes);
    for (size_t i = 0; i < materials.size(); ++i) {
        const MappedMaterial& m = materials[i];
        if (!worn[i] || !m.HasMedium())
            continue;
        // sigma_t = scale * rgb: Mitsuba reads an <rgb> as a reflectance (<= 1), so the
        // colour is the extinction over its largest channel and scale that channel.
        // A channel of zero extinction makes Mitsuba's volpath NaN (it samples distances by a
        // randomly chosen channel); it gets 1e-6 of the largest instead (transmittance off by
        // 1e-6 per unit of the largest's optical depth).
        const glm::vec3 sigmaT = m.sigmaA + glm::vec3(m.sigmaS);
        const float peak = std::max({sigmaT.r, sigmaT.g, sigmaT.b});
        const glm::vec3 colour = glm::max(sigmaT / peak, glm::vec3(1e-6f));
        if (glm::any(glm::lessThan(sigmaT, glm::vec3(1e-6f * peak)))) {
            notes.Add(
                "media with a zero extinction channel: that channel's sigma_t is 1e-6 of the "
                "largest (Mitsuba's volpath returns NaN for 0)");
        }
        const glm::vec3 albedo = glm::vec3(m.sigmaS) / (colour * peak);
        body << "    <medium type=\"homogeneous\" id=\"medium" << i << "\">\n"
             << RgbParam("sigma_t", colour, "        ") << RgbParam("albedo", albedo, "        ")
             << FloatParam("scale", peak, "        ") << "    </medium>\n";
    }
    // Where camera rays start: the eye, or the image plane for the thin lens (near_clip).
    const glm::vec3 rayStart =
        cam.basis.eye + (cam.thinLens ? cam.basis.viewLength : 0.0f) * cam.basis.forward;
    shapes.rayStart = rayStart;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& obj = scene.objects[i];
        const MappedMaterial& m = materials[obj.material];
        body << ShapeXml(obj, int(i), ObjectToWorld(obj.FrameAt(o.frame)), m,
                         m.HasMedium() ? obj.material : -1, shapes, notes);
    }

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
    // The film's format is a parameter (mitsuba -D file_format=pfm) for builds whose EXR
    // writer cannot be used.
    out << "     Integrator: " << integrator.why << ".\n";
    // Samples, resolution, seed and film format are parameters with the converted values as
    // defaults: mitsuba -D spp=4 -D resx=16 -D resy=16 scene.xml renders a preview.
    out << "-->\n<scene version=\"3.0.0\">\n"
        << "    <default name=\"spp\" value=\"" << cam.spp << "\"/>\n"
        << "    <default name=\"resx\" value=\"" << cam.width << "\"/>\n"
        << "    <default name=\"resy\" value=\"" << cam.height << "\"/>\n"
        << "    <default name=\"file_format\" value=\"openexr\"/>\n"
        << "    <default name=\"seed\" value=\"0\"/>\n"
        << "    <integrator type=\"" << integrator.type << "\">\n"
        << "        <integer name=\"max_depth\" value=\"" << o.maxDepth + 1
        << "\"/>\n    </integrator>\n"
        << "    <sensor type=\"" << (cam.thinLens ? "thinlens" : "perspective") << "\">\n"
        << "        <string name=\"fov_axis\" value=\"y\"/>\n"
        << FloatParam("fov", 2.0 * double(scene.camera.fovyDeg), "        ");
    if (cam.thinLens) {
        // The tracer's lens rays start on the image plane at |VIEW| (scenes put emitters
        // behind it, around the eye): near_clip keeps them out of view.
        out << FloatParam("aperture_radius", cam.lensRadius, "        ")
            << FloatParam("focus_distance", cam.focusDistance, "        ")
            << FloatParam("near_clip", cam.basis.viewLength, "        ");
    }
    out << "        <transform name=\"to_world\">\n            <lookat origin=\"" << Triple(b.eye)
        << "\" target=\"" << Triple(b.eye + b.forward) << "\" up=\"" << Triple(b.up)
        << "\"/>\n        </transform>\n"
        << "        <sampler type=\"independent\">\n            <integer name=\"sample_count\" "
           "value=\"$spp\"/>\n            <integer name=\"seed\" value=\"$seed\"/>\n        "
           "</sampler>\n       "
           " <film type=\"hdrfilm\">\n"
        << "            <integer name=\"width\" value=\"$resx\"/>\n"
        << "            <integer name=\"height\" value=\"$resy\"/>\n"
        << "            <string name=\"pixel_format\" value=\"rgb\"/>\n"
        << "            <string name=\"file_format\" value=\"$file_format\"/>\n"
        << "            <string name=\"component_format\" value=\"float32\"/>\n"
        << "            <rfilter type=\"box\"/>\n        </film>\n    </sensor>\n"
        << body.str() << "</scene>\n";
    MitsubaScene result{.xml = out.str()};
    if (shapes.usesSphereMesh)
        result.sideFiles.push_back({stem + ".unit_sphere.obj", UnitSphereObjText()});
    result.sideFiles.insert(result.sideFiles.end(), shapes.meshFiles.begin(),
                            shapes.meshFiles.end());
    return result;
}

}  // namespace aperture
