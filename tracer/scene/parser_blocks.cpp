// The three block types of the 2014 format. A block runs from its header to the next header
// (blank lines do not end it); keys may come in any order, each at most once per block or
// frame, and every key the base code read is required (it had no defaults: missing floats were
// uninitialised memory).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "tracer/scene/scene_parser.h"

namespace aperture {
namespace {

enum class Range { Any, NonNegative, Probability };

struct MaterialKey {
    const char* name;
    float Material::*scalar;  // exactly one of scalar and vector is set
    glm::vec3 Material::*vector;
    Range range;
};

constexpr MaterialKey kMaterialKeys[] = {
    {"RGB", nullptr, &Material::rgb, Range::NonNegative},
    {"SPECEX", &Material::specExponent, nullptr, Range::Any},
    {"SPECRGB", nullptr, &Material::specRgb, Range::NonNegative},
    {"REFL", &Material::refl, nullptr, Range::Probability},
    {"REFR", &Material::refr, nullptr, Range::Probability},
    {"REFRIOR", &Material::ior, nullptr, Range::Any},
    {"SCATTER", &Material::scatter, nullptr, Range::Any},
    {"ABSCOEFF", nullptr, &Material::absCoeff, Range::NonNegative},
    {"RSCTCOEFF", &Material::rsctCoeff, nullptr, Range::NonNegative},
    {"EMITTANCE", &Material::emittance, nullptr, Range::NonNegative},
};

const MaterialKey* FindMaterialKey(std::string_view key) {
    for (const MaterialKey& k : kMaterialKeys)
        if (key == k.name)
            return &k;
    return nullptr;
}

std::string FrameName(size_t index, std::string_view block) {
    return "frame " + std::to_string(index) + " of " + std::string(block);
}

// Shortest form of a sum for messages ("1.1", not std::to_string's "1.100000").
std::string FormatSum(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

bool EndsWithObj(std::string_view s) {
    if (s.size() <= 4)
        return false;
    std::string ext(s.substr(s.size() - 4));
    for (char& c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".obj";
}

// Keys that belong to an OBJECT block after its type line: seeing one of these where the
// type line should be means the type line is missing.
bool IsObjectKey(std::string_view key) {
    return key == "material" || key == "frame" || key == "TRANS" || key == "ROTAT" ||
           key == "SCALE";
}

}  // namespace

void SceneParser::ParseMaterial(size_t begin, size_t end) {
    const Line& header = lines_[begin];
    const int id = ReadHeaderId(header, "material id", int(scene_.materials.size()));
    const std::string block = "MATERIAL " + std::to_string(id);
    Material m;
    m.loc = diag_.Loc(header, header.Key());
    KeySet seen;
    for (size_t i = begin + 1; i < end; ++i) {
        const Line& line = lines_[i];
        std::string_view key = line.Key().text;
        if (key == "SPECX")
            key = "SPECEX";  // the README's spelling; the base code read SPECEX
        const MaterialKey* spec = FindMaterialKey(key);
        if (!spec) {
            IgnoreKey(line, block);
            continue;
        }
        MarkSeen(seen, line, spec->name, block);
        const int count = spec->vector ? 3 : 1;
        const std::array<double, 3> v = ReadReals(line, count);
        for (int k = 0; k < count; ++k) {
            const Token& token = line.tokens[1 + k];
            if (spec->range == Range::NonNegative && v[k] < 0.0)
                diag_.Error(line, token,
                            "negative " + std::string(line.Key().text) + " value " +
                                Quoted(token.text) + " in " + block + " (expected values >= 0)");
            if (spec->range == Range::Probability && (v[k] < 0.0 || v[k] > 1.0))
                diag_.Error(line, token,
                            std::string(line.Key().text) + " " + Quoted(token.text) +
                                " out of range in " + block +
                                " (expected a probability in [0, 1])");
        }
        if (spec->vector)
            m.*(spec->vector) = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
        else
            m.*(spec->scalar) = float(v[0]);
    }
    RequireKeys(seen,
                {"RGB", "SPECEX", "SPECRGB", "REFL", "REFR", "REFRIOR", "SCATTER", "ABSCOEFF",
                 "RSCTCOEFF", "EMITTANCE"},
                header, block);
    // REFL and REFR are probabilities of one choice per hit; the small slack keeps float
    // sums such as .1 + .9 (pr15) legal. Many forks wrote glass as the two flags REFL 1 and
    // REFR 1 (the 2014 README called them booleans): such sums are scaled to 1 with a warning
    // rather than rejected, so those scenes still render.
    const double probabilitySum = double(m.refl) + double(m.refr);
    if (probabilitySum > 1.0 + 1e-6) {
        const KeyUse& refl = seen.at("REFL");
        const KeyUse& refr = seen.at("REFR");
        const KeyUse& later = refl.line > refr.line ? refl : refr;
        m.refl = float(m.refl / probabilitySum);
        m.refr = 1.0f - m.refl;
        diag_.Warn(later.line, later.valueColumn,
                   "REFL + REFR = " + FormatSum(probabilitySum) + " exceeds 1 in " + block +
                       " (they are probabilities of mirror and glass); scaled to REFL " +
                       FormatSum(m.refl) + ", REFR " + FormatSum(m.refr),
                   {"refl-refr-sum", "REFL + REFR above 1 scaled to 1"});
    }
    if (m.refr > 0.0f && m.ior <= 0.0f) {
        const KeyUse& ior = seen.at("REFRIOR");
        diag_.Error(ior.line, ior.valueColumn,
                    "REFRIOR must be > 0 in " + block + " because its REFR is > 0");
    }
    scene_.materials.push_back(m);
}

void SceneParser::ParseCamera(size_t begin, size_t end) {
    const Line& header = lines_[begin];
    if (cameraLine_ != 0)
        diag_.Error(header, header.Key(),
                    "second CAMERA block (the first is at line " + std::to_string(cameraLine_) +
                        "; a scene has one camera)");
    cameraLine_ = header.number;
    WarnExtraTokens(header, 1);
    Camera& camera = scene_.camera;
    camera.loc = diag_.Loc(header, header.Key());
    KeySet statics;
    std::vector<KeySet> frameKeys;
    std::vector<const Line*> frameHeaders;
    float staticDof = 0.0f, staticAperture = 0.0f;

    const auto closeFrame = [&] {
        if (frameHeaders.empty())
            return;
        const std::string name = FrameName(frameHeaders.size() - 1, "CAMERA");
        const KeySet& keys = frameKeys.back();
        RequireKeys(keys, {"EYE", "VIEW", "UP"}, *frameHeaders.back(), name);
        const CameraFrame& f = camera.frames.back();
        const KeyUse& up = keys.at("UP");
        // VIEW is known to be non-zero here; the basis needs cross(VIEW, UP) != 0.
        const float upLength = glm::length(f.up);
        if (upLength == 0.0f)
            diag_.Error(up.line, up.keyColumn,
                        "zero-length UP in " + name + " (expected a direction)");
        if (glm::length(glm::cross(glm::normalize(f.view), f.up / upLength)) < 1e-6f)
            diag_.Error(
                up.line, up.keyColumn,
                "UP is parallel to VIEW in " + name + " (expected an up direction not along VIEW)");
    };

    for (size_t i = begin + 1; i < end; ++i) {
        const Line& line = lines_[i];
        const std::string_view key = line.Key().text;
        if (key == "frame") {
            closeFrame();
            const int n = ReadInts(line, 1, "a frame number")[0];
            const int expected = int(camera.frames.size());
            if (n != expected)
                diag_.Error(line, line.tokens[1],
                            "frame " + std::to_string(n) +
                                " out of order in CAMERA (expected frame " +
                                std::to_string(expected) + ")");
            CameraFrame f;
            f.loc = diag_.Loc(line, line.Key());
            camera.frames.push_back(f);
            frameKeys.emplace_back();
            frameHeaders.push_back(&line);
            continue;
        }
        const bool inFrame = !camera.frames.empty();
        const std::string block =
            inFrame ? FrameName(camera.frames.size() - 1, "CAMERA") : "CAMERA";
        if (key == "RES") {
            MarkSeen(statics, line, key, "CAMERA");
            const std::array<int, 2> res = ReadInts(line, 2, "2 integers");
            for (int k = 0; k < 2; ++k)
                if (res[k] <= 0)
                    diag_.Error(line, line.tokens[1 + k],
                                "non-positive RES value " + Quoted(line.tokens[1 + k].text) +
                                    " (expected a positive width and height in pixels)");
            camera.width = res[0];
            camera.height = res[1];
        } else if (key == "FOVY") {
            MarkSeen(statics, line, key, "CAMERA");
            camera.fovyDeg = ReadReal(line);
            if (!(camera.fovyDeg > 0.0f && camera.fovyDeg < 90.0f))
                diag_.Error(line, line.tokens[1],
                            "FOVY " + Quoted(line.tokens[1].text) +
                                " out of range (expected a vertical half-angle in degrees, "
                                "0 < FOVY < 90)");
        } else if (key == "ITERATIONS") {
            MarkSeen(statics, line, key, "CAMERA");
            camera.iterations = ReadInts(line, 1, "1 integer")[0];
            if (camera.iterations <= 0)
                diag_.Error(line, line.tokens[1],
                            "non-positive ITERATIONS " + Quoted(line.tokens[1].text) +
                                " (expected a positive number of samples per pixel)");
        } else if (key == "FILE") {
            MarkSeen(statics, line, key, "CAMERA");
            if (line.tokens.size() < 2)
                diag_.Error(line, line.Key(), "missing value for FILE (expected a file name)");
            camera.file = std::string(line.tokens[1].text);
            WarnExtraTokens(line, 2);
        } else if (key == "EYE" || key == "VIEW" || key == "UP") {
            if (!inFrame)
                diag_.Error(line, line.Key(),
                            std::string(key) +
                                " before the first frame of CAMERA (expected "
                                "'frame 0' first)");
            MarkSeen(frameKeys.back(), line, key, block);
            CameraFrame& f = camera.frames.back();
            const glm::vec3 v = ReadVec3(line);
            if (key == "EYE")
                f.eye = v;
            if (key == "UP")
                f.up = v;
            if (key == "VIEW") {
                if (glm::length(v) == 0.0f)
                    diag_.Error(line, line.Key(),
                                "zero-length VIEW in " + block + " (expected a view direction)");
                f.view = v;
            }
        } else if (key == "DOF" || key == "APERATURE") {
            // Per frame (pr15) or in the static part, where it serves every frame without its own.
            MarkSeen(inFrame ? frameKeys.back() : statics, line, key, block);
            const float v = ReadReal(line);
            if (v < 0.0f)
                diag_.Error(line, line.tokens[1],
                            "negative " + std::string(key) + " " + Quoted(line.tokens[1].text) +
                                " in " + block + " (expected a value >= 0; 0 = pinhole)");
            float& target =
                inFrame ? (key == "DOF" ? camera.frames.back().dof : camera.frames.back().aperture)
                        : (key == "DOF" ? staticDof : staticAperture);
            target = v;
        } else {
            IgnoreKey(line, block);
        }
    }
    closeFrame();
    RequireKeys(statics, {"RES", "FOVY", "ITERATIONS", "FILE"}, header, "CAMERA");
    if (camera.frames.empty())
        diag_.Error(header, header.Key(),
                    "CAMERA has no frames (expected 'frame 0' with EYE, VIEW and UP)");
    for (size_t k = 0; k < camera.frames.size(); ++k) {
        if (!frameKeys[k].count("DOF"))
            camera.frames[k].dof = staticDof;
        if (!frameKeys[k].count("APERATURE"))
            camera.frames[k].aperture = staticAperture;
    }
}

void SceneParser::ParseObjectType(const Line& line, Object& object) {
    const Token& last = line.tokens.back();
    if (EndsWithObj(last.text)) {
        // The last token, so that `mesh tetra.obj` (the README's form) works; Windows paths
        // get forward slashes.
        std::string written(last.text);
        std::replace(written.begin(), written.end(), '\\', '/');
        std::filesystem::path path(written);
        if (path.is_relative() && !baseDir_.empty())
            path = std::filesystem::path(baseDir_) / path;
        object.type = ShapeType::Mesh;
        object.meshPath = path.lexically_normal().generic_string();
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec))
            diag_.Error(line, last,
                        "OBJ file " + Quoted(last.text) + " not found (looked for " +
                            Quoted(object.meshPath) + ")");
        return;
    }
    const std::string_view type = line.Key().text;
    if (type == "cube" || type == "sphere") {
        object.type = type == "cube" ? ShapeType::Cube : ShapeType::Sphere;
        WarnExtraTokens(line, 1);
        return;
    }
    diag_.Error(line, line.Key(),
                "unknown object type " + Quoted(type) +
                    " (expected cube, sphere or a path ending in .obj)");
}

void SceneParser::ParseObject(size_t begin, size_t end) {
    const Line& header = lines_[begin];
    const int id = ReadHeaderId(header, "object id", int(scene_.objects.size()));
    const std::string block = "OBJECT " + std::to_string(id);
    Object object;
    object.loc = diag_.Loc(header, header.Key());
    ObjectSource source;
    size_t i = begin + 1;
    if (i == end || IsObjectKey(lines_[i].Key().text))
        diag_.Error(header, header.Key(),
                    block +
                        " is missing its type line (expected cube, sphere or a path ending "
                        "in .obj after the OBJECT line)");
    ParseObjectType(lines_[i++], object);

    KeySet objectKeys;
    std::vector<KeySet> frameKeys;
    std::vector<const Line*> frameHeaders;
    const auto closeFrame = [&] {
        if (frameHeaders.empty())
            return;
        RequireKeys(frameKeys.back(), {"TRANS", "ROTAT", "SCALE"}, *frameHeaders.back(),
                    FrameName(frameHeaders.size() - 1, block));
    };
    for (; i < end; ++i) {
        const Line& line = lines_[i];
        const std::string_view key = line.Key().text;
        const bool inFrame = !object.frames.empty();
        const std::string where = inFrame ? FrameName(object.frames.size() - 1, block) : block;
        if (key == "material") {
            MarkSeen(objectKeys, line, key, block);
            object.material = ReadInts(line, 1, "a material id")[0];
            source.material = KeyUse{line.number, line.Key().column, line.tokens[1].column};
        } else if (key == "frame") {
            closeFrame();
            const int n = ReadInts(line, 1, "a frame number")[0];
            const int expected = int(object.frames.size());
            if (n != expected)
                diag_.Error(line, line.tokens[1],
                            "frame " + std::to_string(n) + " out of order in " + block +
                                " (expected frame " + std::to_string(expected) + ")");
            object.frames.emplace_back();
            frameKeys.emplace_back();
            frameHeaders.push_back(&line);
            source.frames.push_back(KeyUse{line.number, line.Key().column, line.tokens[1].column});
        } else if (key == "TRANS" || key == "ROTAT" || key == "SCALE") {
            if (!inFrame)
                diag_.Error(line, line.Key(),
                            std::string(key) + " before the first frame of " + block +
                                " (expected 'frame 0' first)");
            MarkSeen(frameKeys.back(), line, key, where);
            const glm::vec3 v = ReadVec3(line);
            ObjectFrame& f = object.frames.back();
            if (key == "TRANS")
                f.translate = v;
            if (key == "ROTAT")
                f.rotateDeg = v;
            if (key == "SCALE") {
                // A zero scale makes the object matrix singular (no inverse for intersection).
                for (int k = 0; k < 3; ++k)
                    if (v[k] == 0.0f)
                        diag_.Error(line, line.tokens[1 + k],
                                    "SCALE component " + Quoted(line.tokens[1 + k].text) +
                                        " is zero in " + where + " (expected a non-zero scale)");
                f.scale = v;
            }
        } else {
            IgnoreKey(line, where);
        }
    }
    closeFrame();
    RequireKeys(objectKeys, {"material"}, header, block);
    if (object.frames.empty())
        diag_.Error(header, header.Key(),
                    block + " has no frames (expected 'frame 0' with TRANS, ROTAT and SCALE)");
    scene_.objects.push_back(std::move(object));
    objectSources_.push_back(std::move(source));
}

}  // namespace aperture
