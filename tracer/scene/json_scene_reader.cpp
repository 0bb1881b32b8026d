// The JSON edition: Materials (by name, ids in sorted name order as the base's std::map gave
// them), Camera (LOOKAT point) and Objects, onto the one scene model.
#include "tracer/scene/json_scene_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tracer/scene/json_reader_context.h"
#include "tracer/scene/mesh_path_resolver.h"

namespace aperture {
namespace {

using nlohmann::json;

// Depth-of-field spellings of two or more forks (docs/scene-editions.md), onto the model's
// focus distance (DOF) and lens radius.
constexpr const char* kFocusDistanceKeys[] = {"FOCAL_DISTANCE", "FOCALDIST", "FOCALDISTANCE",
                                              "FOCALLENGTH", "FOCAL_DIST"};
constexpr const char* kLensRadiusKeys[] = {"APERTURE", "LENSRADIUS", "LENS_RADIUS", "RADIUS"};
// Mesh path spellings; FILE is the most common (11 forks) and is taken as the canonical one.
constexpr const char* kMeshPathKeys[] = {"FILE",     "PATH",      "MESH",   "FILENAME",
                                         "FILEPATH", "FILE_PATH", "OBJFILE"};
constexpr const char* kMeshTypes[] = {"mesh",       "gltf",      "obj",     "custom",
                                      "custom_obj", "mesh_gltf", "obj_file"};

template <size_t N>
bool In(std::string_view key, const char* const (&list)[N]) {
    for (const char* k : list)
        if (key == k)
            return true;
    return false;
}

bool In(std::string_view key, std::initializer_list<const char*> list) {
    for (const char* k : list)
        if (key == k)
            return true;
    return false;
}

std::string Lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return out;
}

class JsonSceneReader {
public:
    JsonSceneReader(JsonReadContext& cx, std::string baseDir) : cx_(cx), baseDir_(baseDir) {}

    Scene Read(const json& root, const std::string& fileName) {
        scene_.path = fileName;
        if (!root.is_object())
            cx_.Error("", "the JSON scene is not an object (expected Materials, Camera, Objects)");
        for (const auto& [key, value] : root.items())
            if (key != "Materials" && key != "Camera" && key != "Objects")
                cx_.Warn(JsonPointerChild("", key),
                         "top-level key " + Quoted(key) + " is not part of the format; ignored");
        if (root.contains("Materials"))
            ReadMaterials(root["Materials"]);
        if (!root.contains("Camera"))
            cx_.Error("", "no Camera in the scene");
        ReadCamera(root["Camera"]);
        if (root.contains("Objects"))
            ReadObjects(root["Objects"]);
        if (scene_.objects.empty())
            cx_.Error("", "no Objects in the scene");
        return std::move(scene_);
    }

private:
    void ReadMaterials(const json& materials) {
        if (!materials.is_object())
            cx_.Error("/Materials", "Materials is not an object of named materials");
        // nlohmann's objects are sorted maps: the base code numbered materials in name order.
        for (const auto& [name, value] : materials.items()) {
            ids_.emplace(name, int(scene_.materials.size()));
            scene_.materials.push_back(
                ReadJsonMaterial(cx_, value, JsonPointerChild("/Materials", name), name));
        }
    }

    void ReadCamera(const json& camera) {
        const std::string at = "/Camera";
        if (!camera.is_object())
            cx_.Error(at, "Camera is not an object");
        Camera& c = scene_.camera;
        c.loc = cx_.Loc(at);
        const auto need = [&](const char* key) -> const json& {
            if (!camera.contains(key))
                cx_.Error(at, std::string("Camera is missing ") + key);
            return camera[key];
        };
        const auto pointer = [&](std::string_view key) { return JsonPointerChild(at, key); };
        const json& res = need("RES");
        if (!res.is_array() || res.size() != 2)
            cx_.Error(pointer("RES"), "RES is not [width, height]");
        c.width = Integer(res[0], pointer("RES") + "/0", "RES width", 1, 1 << 16);
        c.height = Integer(res[1], pointer("RES") + "/1", "RES height", 1, 1 << 16);
        c.fovyDeg = float(cx_.Number(need("FOVY"), pointer("FOVY"), "FOVY"));
        if (!(c.fovyDeg > 0.0f && c.fovyDeg < 90.0f))
            cx_.Error(pointer("FOVY"),
                      "FOVY out of range (expected a vertical half-angle in degrees, 0 < FOVY "
                      "< 90)");
        c.iterations = Integer(need("ITERATIONS"), pointer("ITERATIONS"), "ITERATIONS", 1,
                               std::numeric_limits<int>::max());
        if (camera.contains("DEPTH")) {
            c.maxDepth = Integer(camera["DEPTH"], pointer("DEPTH"), "DEPTH", 0, 64);
            if (c.maxDepth == 0)
                cx_.Tolerate(pointer("DEPTH"), "DEPTH 0 is not a path depth (expected 1 to 64)",
                             "ignored (--max-depth decides)");
        }
        if (camera.contains("FILE") && camera["FILE"].is_string()) {
            c.file = camera["FILE"].get<std::string>();
        } else {
            c.file = "scene";
            cx_.Tolerate(at, "Camera has no FILE (a string)", "output named 'scene'");
        }
        CameraFrame f;
        f.loc = c.loc;
        f.eye = cx_.Vec3(need("EYE"), pointer("EYE"), "EYE");
        const glm::vec3 lookAt = cx_.Vec3(need("LOOKAT"), pointer("LOOKAT"), "LOOKAT");
        if (glm::length(lookAt - f.eye) == 0.0f)
            cx_.Error(pointer("LOOKAT"), "LOOKAT equals EYE (expected a point to look at)");
        f.view = glm::normalize(lookAt - f.eye);
        if (camera.contains("UP"))
            f.up = cx_.Vec3(camera["UP"], pointer("UP"), "UP");
        else
            cx_.Tolerate(at, "Camera has no UP", "read as 0 1 0 (the base code's world up)");
        if (glm::length(f.up) == 0.0f ||
            glm::length(glm::cross(f.view, glm::normalize(f.up))) < 1e-6f)
            cx_.Error(pointer("UP"), "UP is zero or parallel to the view direction");
        float lensRadius = 0.0f;
        for (const auto& [key, value] : camera.items()) {
            if (In(key, {"RES", "FOVY", "ITERATIONS", "DEPTH", "FILE", "EYE", "LOOKAT", "UP"}))
                continue;
            if (key == "DOF" || In(key, kFocusDistanceKeys)) {
                f.dof = float(cx_.Number(value, pointer(key), key));
                if (key != "DOF")
                    cx_.Note(pointer(key),
                             "read " + Quoted(key) + " as the focus distance (Aperture's DOF)");
            } else if (In(key, kLensRadiusKeys)) {
                lensRadius = float(cx_.Number(value, pointer(key), key));
                cx_.Note(pointer(key),
                         "read " + Quoted(key) +
                             " as the lens radius in world units (Aperture's APERATURE, "
                             "converted to its units)");
            } else {
                cx_.Warn(pointer(key),
                         "unknown key " + Quoted(key) +
                             " in Camera; ignored (depth of field: FOCAL_DISTANCE and "
                             "LENSRADIUS)",
                         {"camera-key:" + key, Quoted(key) + " in Camera ignored"});
            }
        }
        if (f.dof < 0.0f || lensRadius < 0.0f)
            cx_.Error(at, "negative focus distance or lens radius in Camera");
        // The model's aperture is in the format author's units (camera.cpp): radius =
        // 0.5 * APERATURE * |VIEW| * tan(FOVY) / RES_y, with |VIEW| = 1 here.
        if (lensRadius > 0.0f)
            f.aperture = 2.0f * lensRadius * float(c.height) / std::tan(glm::radians(c.fovyDeg));
        c.frames.push_back(f);
    }

    void ReadObjects(const json& objects) {
        if (!objects.is_array())
            cx_.Error("/Objects", "Objects is not an array");
        for (size_t k = 0; k < objects.size(); ++k)
            ReadObject(objects[k], "/Objects/" + std::to_string(k), k);
    }

    void ReadObject(const json& value, const std::string& at, size_t index) {
        const std::string where = "object " + std::to_string(index);
        if (!value.is_object())
            cx_.Error(at, where + " is not an object");
        const auto pointer = [&](std::string_view key) { return JsonPointerChild(at, key); };
        Object object;
        object.loc = cx_.Loc(at);
        const std::string type = value.contains("TYPE") && value["TYPE"].is_string()
                                     ? value["TYPE"].get<std::string>()
                                     : std::string();
        const std::string lower = Lower(type);
        if (lower == "cube" || lower == "sphere") {
            object.type = lower == "cube" ? ShapeType::Cube : ShapeType::Sphere;
            if (type != lower)
                cx_.Tolerate(pointer("TYPE"),
                             "TYPE " + Quoted(type) + " of " + where +
                                 " (the base code's types are lower case)",
                             "read as " + lower);
        } else if (In(lower, kMeshTypes)) {
            ReadMeshPath(value, at, where, object);
        } else {
            // The base code made every other TYPE a sphere; skipping it is the honest reading.
            cx_.Tolerate(value.contains("TYPE") ? pointer("TYPE") : at,
                         "unknown object TYPE " + Quoted(type) + " of " + where +
                             " (expected cube, sphere or mesh)",
                         "object skipped",
                         {"object-type:" + type, "objects of TYPE " + Quoted(type) + " skipped"});
            return;
        }
        object.material = MaterialId(value, at, where);
        ObjectFrame frame;
        const auto transform = [&](const char* key, glm::vec3 fallback) {
            if (value.contains(key))
                return cx_.Vec3(value[key], pointer(key), std::string(key) + " of " + where);
            cx_.Tolerate(at, where + " has no " + key, "read as the identity");
            return fallback;
        };
        frame.translate = transform("TRANS", glm::vec3(0.0f));
        frame.rotateDeg = transform("ROTAT", glm::vec3(0.0f));
        frame.scale = transform("SCALE", glm::vec3(1.0f));
        for (int k = 0; k < 3; ++k)
            if (frame.scale[k] == 0.0f)
                cx_.Error(pointer("SCALE"), "SCALE of " + where + " has a zero component");
        object.frames.push_back(frame);
        for (const auto& [key, v] : value.items())
            if (key != "TYPE" && key != "MATERIAL" && key != "TRANS" && key != "ROTAT" &&
                key != "SCALE" && !In(key, kMeshPathKeys))
                cx_.Warn(pointer(key), "unknown key " + Quoted(key) + " in " + where + "; ignored",
                         {"object-key:" + key, Quoted(key) + " in Objects ignored"});
        scene_.objects.push_back(std::move(object));
    }

    void ReadMeshPath(const json& value, const std::string& at, const std::string& where,
                      Object& object) {
        for (const char* key : kMeshPathKeys) {
            if (!value.contains(key) || !value[key].is_string())
                continue;
            const std::string pointer = JsonPointerChild(at, key);
            const std::string written = value[key].get<std::string>();
            if (std::string_view(key) != "FILE")
                cx_.Note(pointer, "read " + Quoted(key) + " as the mesh path (FILE)");
            const MeshLookup lookup = FindMeshFile(written, baseDir_);
            if (!lookup.found) {
                const std::string tried = DescribeMeshSearch(lookup);
                cx_.Error(pointer,
                          "mesh file " + Quoted(written) + " not found (looked for " + tried + ")");
            }
            if (!lookup.how.empty())
                cx_.Note(pointer, "mesh " + Quoted(written) + " is not where it says; found " +
                                      Quoted(lookup.path) + " " + lookup.how);
            object.type = ShapeType::Mesh;
            object.meshPath = lookup.path;
            return;
        }
        cx_.Error(at, where + " is a mesh without a FILE (a path string)");
    }

    int MaterialId(const json& value, const std::string& at, const std::string& where) {
        const std::string pointer = JsonPointerChild(at, "MATERIAL");
        if (scene_.materials.empty())
            cx_.Error(at, where + " has a material but the scene defines none");
        const std::string first = ids_.begin()->first;
        if (!value.contains("MATERIAL")) {
            cx_.Tolerate(at, where + " has no MATERIAL", "used " + Quoted(first));
            return 0;
        }
        const json* name = &value["MATERIAL"];
        if (name->is_array() && name->size() == 1 && (*name)[0].is_string()) {
            cx_.Tolerate(pointer, "MATERIAL of " + where + " is a list", "used its one name");
            name = &(*name)[0];
        }
        if (!name->is_string())
            cx_.Error(pointer, "MATERIAL of " + where + " is not a material name");
        const auto it = ids_.find(name->get<std::string>());
        if (it == ids_.end()) {
            cx_.Tolerate(
                pointer,
                "material " + Quoted(name->get<std::string>()) + " of " + where + " is not defined",
                "used " + Quoted(first) + ", the first by name, as the base code did");
            return 0;
        }
        return it->second;
    }

    int Integer(const json& value, const std::string& pointer, const std::string& what, int min,
                int max) {
        const double v = cx_.Number(value, pointer, what);
        if (v != std::floor(v) || v < min || v > max)
            cx_.Error(pointer, what + " is not an integer from " + std::to_string(min) + " to " +
                                   std::to_string(max));
        return int(v);
    }

    JsonReadContext& cx_;
    std::string baseDir_;
    Scene scene_;
    std::map<std::string, int> ids_;
};

}  // namespace

JsonPosition JsonReadContext::At(std::string_view pointer) const {
    std::string p(pointer);
    while (true) {
        if (const auto it = map_.values.find(p); it != map_.values.end())
            return it->second;
        const size_t slash = p.rfind('/');
        if (slash == std::string::npos)
            return {};
        p.resize(slash);
    }
}

double JsonReadContext::Number(const json& value, std::string_view pointer, std::string_view what) {
    if (!value.is_number())
        Error(pointer, std::string(what) + " is not a number");
    const double v = value.get<double>();
    if (!std::isfinite(v) || std::fabs(v) > double(std::numeric_limits<float>::max()))
        Error(pointer, std::string(what) + " is out of range");
    return v;
}

glm::vec3 JsonReadContext::Vec3(const json& value, std::string_view pointer,
                                std::string_view what) {
    if (!value.is_array() || value.size() != 3)
        Error(pointer, std::string(what) + " is not three numbers [x, y, z]");
    glm::vec3 v;
    for (int k = 0; k < 3; ++k)
        v[k] =
            float(Number(value[size_t(k)], std::string(pointer) + "/" + std::to_string(k), what));
    return v;
}

Scene ReadJsonScene(std::string_view text, const std::string& fileName, const std::string& baseDir,
                    const ParseOptions& options) {
    JsonSourceMap map = MapJsonSource(text);
    const std::vector<JsonRepair> repairs = map.repairs;
    std::string cleaned = std::move(map.cleaned);
    JsonReadContext cx(fileName, options.strict, std::move(map));
    for (const JsonRepair& r : repairs)
        cx.diag.Tolerate(r.at.line, r.at.column, r.what + " (JSON has none)", "skipped",
                         {"json:" + r.what, r.what + "s skipped"});
    json root;
    try {
        root = json::parse(cleaned);
    } catch (const json::exception& e) {
        // Syntax errors (parse_error) know their byte; a number too large for a double
        // (out_of_range 406) names its text, which is found in the file.
        std::string message = e.what();
        if (const size_t bracket = message.find("] "); bracket != std::string::npos)
            message = message.substr(bracket + 2);
        if (message.rfind("parse error", 0) == 0)
            if (const size_t colon = message.find(": "); colon != std::string::npos)
                message = message.substr(colon + 2);
        size_t byte = 0;
        if (const auto* parse = dynamic_cast<const json::parse_error*>(&e))
            byte = parse->byte > 0 ? parse->byte - 1 : 0;
        else if (const size_t q = message.find('\''); q != std::string::npos)
            byte = std::min(cleaned.find(message.substr(q + 1, message.find('\'', q + 1) - q - 1)),
                            cleaned.size());
        const JsonPosition p = PositionOfByte(cleaned, byte);
        cx.diag.Error(p.line, p.column, "not valid JSON: " + message);
    }
    JsonSceneReader reader(cx, baseDir);
    Scene scene = reader.Read(root, fileName);
    scene.warnings = cx.diag.TakeWarnings(&scene.repeatedWarnings);
    scene.notes = cx.diag.TakeNotes();
    return scene;
}

}  // namespace aperture
