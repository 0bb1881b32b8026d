// The MATERIAL and OBJECT blocks of the text editions. A block runs from its header to the
// next header (blank lines do not end it: the 2015 base code ended blocks there, but what it
// then skipped was only ever stray lines); keys may come in any order, each at most once per
// block or frame. Every key the edition's base code read is required (it had no defaults:
// missing floats were uninitialised memory); tolerant mode reads a missing one as 0.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "tracer/scene/mesh_path_resolver.h"
#include "tracer/scene/scene_parser.h"
#include "tracer/util/did_you_mean.h"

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

const std::vector<std::string>& MaterialKeyNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const MaterialKey& k : kMaterialKeys)
            n.emplace_back(k.name);
        return n;
    }();
    return names;
}

const MaterialKey* FindMaterialKey(std::string_view key) {
    for (const MaterialKey& k : kMaterialKeys)
        if (key == k.name)
            return &k;
    return nullptr;
}

// Shortest form of a sum for messages ("1.1", not std::to_string's "1.100000").
std::string FormatSum(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// 2015 forks' mesh keys (docs/scene-editions.md): a `mesh` type line, then the path.
bool IsForkMeshKey(std::string_view key) {
    return key == "FILE" || key == "OBJFILE" || key == "FILENAME" || key == "PATH";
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
    const std::optional<int> id = ReadHeaderId(header, "material id", int(scene_.materials.size()));
    if (!id)
        return;
    if (diag_.strict()) {
        ParseMaterialBlock(begin, end, *id);
        return;
    }
    try {
        ParseMaterialBlock(begin, end, *id);
    } catch (const SceneError& e) {
        // Kept as a black placeholder so later ids stay as written; CheckScene raises the
        // error if an object uses it.
        Material placeholder;
        placeholder.loc = diag_.Loc(header, header.Key());
        unreadableMaterials_.emplace(*id, e.what());
        scene_.materials.push_back(placeholder);
    }
}

void SceneParser::ParseMaterialBlock(size_t begin, size_t end, int id) {
    const Line& header = lines_[begin];
    const std::string block = "MATERIAL " + std::to_string(id);
    Material m;
    m.loc = diag_.Loc(header, header.Key());
    KeySet seen;
    std::vector<const Line*> unknown;  // lines whose key is no material key (typos among them)
    for (size_t i = begin + 1; i < end; ++i) {
        const Line& line = lines_[i];
        std::string_view key = line.Key().text;
        if (key == "SPECX")
            key = "SPECEX";  // the README's spelling; the base code read SPECEX
        const MaterialKey* spec = FindMaterialKey(key);
        if (!spec) {
            IgnoreKey(line, block, MaterialKeyNames());
            unknown.push_back(&line);
            continue;
        }
        MarkSeen(seen, line, spec->name, block);
        const int count = spec->vector ? 3 : 1;
        std::array<Token, 3> tokens;
        std::array<double, 3> v = ReadReals(line, count, &tokens);
        const std::string name(line.Key().text);
        for (int k = 0; k < count; ++k) {
            const Token& token = tokens[size_t(k)];
            if (spec->range == Range::NonNegative && v[k] < 0.0) {
                diag_.Tolerate(line, token,
                               "negative " + name + " value " + Quoted(token.text) + " in " +
                                   block + " (expected values >= 0)",
                               "clamped to 0");
                v[k] = 0.0;
            }
            if (spec->range == Range::Probability && (v[k] < 0.0 || v[k] > 1.0)) {
                const double clamped = v[k] < 0.0 ? 0.0 : 1.0;
                diag_.Tolerate(line, token,
                               name + " " + Quoted(token.text) + " out of range in " + block +
                                   " (expected a probability in [0, 1])",
                               "clamped to " + FormatSum(clamped),
                               {"probability-range", "REFL or REFR outside [0, 1] clamped"});
                v[k] = clamped;
            }
        }
        if (spec->vector)
            m.*(spec->vector) = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
        else
            m.*(spec->scalar) = float(v[0]);
    }
    // 2015 dropped the medium keys (SCATTER, ABSCOEFF, RSCTCOEFF): 7 lines per material.
    std::vector<const char*> required = {"RGB",  "SPECEX",  "SPECRGB",  "REFL",
                                         "REFR", "REFRIOR", "EMITTANCE"};
    if (edition_ == Edition::Cis2014)
        required.insert(required.end(), {"SCATTER", "ABSCOEFF", "RSCTCOEFF"});
    for (const char* key : required) {
        if (seen.count(key))
            continue;
        // A misspelt key is the likely cause: the message goes to the typo's line and column.
        const Line* typo = nullptr;
        for (const Line* u : unknown) {
            if (NearestWord(std::string(u->Key().text), {key}) == key)
                typo = u;
        }
        const WarningKind kind{std::string("missing:") + key,
                               std::string("missing ") + key + " in MATERIAL blocks read as 0"};
        if (typo) {
            diag_.Tolerate(*typo, typo->Key(),
                           block + " is missing " + key + ": " + Quoted(typo->Key().text) +
                               " here looks like it misspelt",
                           "read as 0", kind);
        } else {
            diag_.Tolerate(header, header.Key(), block + " is missing " + key, "read as 0", kind);
        }
    }
    CheckMaterialProbabilities(seen, header, block, m);
    scene_.materials.push_back(m);
}

void SceneParser::CheckMaterialProbabilities(const KeySet& seen, const Line& header,
                                             const std::string& block, Material& m) {
    const auto use = [&](const char* key) {
        const auto it = seen.find(std::string_view(key));
        return it != seen.end() ? it->second
                                : KeyUse{header.number, header.Key().column, header.Key().column};
    };
    // REFL and REFR are probabilities of one choice per hit; the small slack keeps float
    // sums such as .1 + .9 (pr15) legal. Many forks wrote glass as the two flags REFL 1 and
    // REFR 1 (the 2014 README called them booleans): such sums are scaled to 1 with a warning
    // rather than rejected, so those scenes still render.
    const double probabilitySum = double(m.refl) + double(m.refr);
    if (probabilitySum > 1.0 + 1e-6) {
        const KeyUse refl = use("REFL");
        const KeyUse refr = use("REFR");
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
        const KeyUse ior = use("REFRIOR");
        diag_.Tolerate(ior.line, ior.valueColumn,
                       "REFRIOR must be > 0 in " + block + " because its REFR is > 0",
                       "read as 1.5 (ordinary glass)");
        m.ior = 1.5f;
    }
}

void SceneParser::SetMeshPath(const Line& line, const Token& first, std::string_view written,
                              Object& object) {
    object.type = ShapeType::Mesh;
    const MeshLookup lookup = FindMeshFile(written, baseDir_);
    object.meshPath = lookup.path;
    if (!lookup.found) {
        const std::string tried = DescribeMeshSearch(lookup);
        const bool obj = written.size() >= 4 && (written.substr(written.size() - 4) == ".obj" ||
                                                 written.substr(written.size() - 4) == ".OBJ");
        diag_.Error(line, first,
                    std::string(obj ? "OBJ file " : "mesh file ") + Quoted(written) +
                        " not found (looked for " + tried + ")");
    }
    if (!lookup.how.empty())
        diag_.Note(line.number, first.column,
                   "mesh " + Quoted(written) + " is not where it says; found " +
                       Quoted(lookup.path) + " " + lookup.how);
}

bool SceneParser::ParseObjectType(const Line& line, Object& object) {
    // The whole rest of the line, so that Windows paths with spaces (C:\Users\Zhen Gou\...)
    // stay one path.
    const Token& first = line.Key();
    const Token& last = line.tokens.back();
    const char* lineEnd = last.text.data() + last.text.size();
    if (HasMeshExtension(last.text)) {
        // `mesh tetra.obj` (the README's form) names the path after the word mesh.
        const bool keyword =
            line.tokens.size() > 1 && (first.text == "mesh" || first.text == "obj");
        const Token& start = keyword ? line.tokens[1] : first;
        SetMeshPath(line, start,
                    std::string_view(start.text.data(), size_t(lineEnd - start.text.data())),
                    object);
        return true;
    }
    const std::string_view type = first.text;
    if (type == "cube" || type == "sphere") {
        object.type = type == "cube" ? ShapeType::Cube : ShapeType::Sphere;
        WarnExtraTokens(line, 1);
        return true;
    }
    // 2015 forks: a bare `mesh` (or `obj`) type line, the path in a later FILE-like line.
    if ((type == "mesh" || type == "obj") && line.tokens.size() == 1) {
        object.type = ShapeType::Mesh;
        return false;
    }
    diag_.Error(line, line.Key(),
                "unknown object type " + Quoted(type) +
                    " (expected cube, sphere or a path ending in .obj, .gltf or .glb)");
}

void SceneParser::ParseObject(size_t begin, size_t end) {
    const Line& header = lines_[begin];
    const std::optional<int> id = ReadHeaderId(header, "object id", int(scene_.objects.size()));
    if (!id)
        return;
    const std::string block = "OBJECT " + std::to_string(*id);
    Object object;
    object.loc = diag_.Loc(header, header.Key());
    ObjectSource source;
    size_t i = begin + 1;
    if (i == end || IsObjectKey(lines_[i].Key().text))
        diag_.Error(header, header.Key(),
                    block +
                        " is missing its type line (expected cube, sphere or a path ending "
                        "in .obj after the OBJECT line)");
    const Line& typeLine = lines_[i];
    bool hasShape = ParseObjectType(lines_[i++], object);

    KeySet objectKeys;
    std::vector<KeySet> frameKeys;
    std::vector<const Line*> frameHeaders;
    bool explicitFrames = false;
    const auto closeFrame = [&] {
        if (frameHeaders.empty())
            return;
        RequireKeys(frameKeys.back(), {"TRANS", "ROTAT", "SCALE"}, *frameHeaders.back(),
                    explicitFrames ? FrameName(frameHeaders.size() - 1, block) : block);
    };
    for (; i < end; ++i) {
        const Line& line = lines_[i];
        const std::string_view key = line.Key().text;
        const bool inFrame = !object.frames.empty();
        const std::string where =
            inFrame && explicitFrames ? FrameName(object.frames.size() - 1, block) : block;
        if (key == "MATERIAL" && !inFrame)
            diag_.Tolerate(line, line.Key(),
                           "'MATERIAL' in " + block + " (an object's material line is 'material')",
                           "read as its material line",
                           {"capital-material", "'MATERIAL' lines read as 'material'"});
        if (key == "material" || (key == "MATERIAL" && !inFrame)) {
            MarkSeen(objectKeys, line, "material", block);
            object.material = ReadInts(line, 1, "a material id")[0];
            source.material = KeyUse{line.number, line.Key().column, line.tokens[1].column};
        } else if (key == "frame") {
            if (inFrame && !explicitFrames)
                diag_.Error(line, line.Key(),
                            "frame line after TRANS, ROTAT or SCALE in " + block +
                                " (keyframes start with 'frame 0')");
            explicitFrames = true;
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
            if (!inFrame && TextEditionHasFrames())
                diag_.Error(line, line.Key(),
                            std::string(key) + " before the first frame of " + block +
                                " (expected 'frame 0' first)");
            if (!inFrame) {  // 2015 on: one pose, no frame lines
                object.frames.emplace_back();
                frameKeys.emplace_back();
                frameHeaders.push_back(&header);
                source.frames.push_back(KeyUse{header.number, header.Key().column, 0});
            }
            MarkSeen(frameKeys.back(), line, key, where);
            std::array<Token, 3> tokens;
            const std::array<double, 3> d = ReadReals(line, 3, &tokens);
            const glm::vec3 v{float(d[0]), float(d[1]), float(d[2])};
            ObjectFrame& f = object.frames.back();
            if (key == "TRANS")
                f.translate = v;
            if (key == "ROTAT")
                f.rotateDeg = v;
            if (key == "SCALE") {
                // A zero scale makes the object matrix singular (no inverse for intersection).
                for (int k = 0; k < 3; ++k)
                    if (v[k] == 0.0f)
                        diag_.Error(line, tokens[size_t(k)],
                                    "SCALE component " + Quoted(tokens[size_t(k)].text) +
                                        " is zero in " + where + " (expected a non-zero scale)");
                f.scale = v;
            }
        } else if (!hasShape && !IsForkMeshKey(key) && HasMeshExtension(line.tokens.back().text)) {
            // A `mesh` type line and the path on the next line (a 2017 fork).
            const Token& last = line.tokens.back();
            SetMeshPath(line, line.Key(),
                        std::string_view(
                            line.Key().text.data(),
                            size_t(last.text.data() + last.text.size() - line.Key().text.data())),
                        object);
            hasShape = true;
        } else if (!hasShape && IsForkMeshKey(key) && line.tokens.size() > 1) {
            const Token& last = line.tokens.back();
            const char* lineEnd = last.text.data() + last.text.size();
            diag_.Note(line.number, line.Key().column,
                       "read " + Quoted(key) +
                           " as the mesh path (a 2015 fork's spelling; the format's is the "
                           "path itself on the type line)");
            SetMeshPath(line, line.tokens[1],
                        std::string_view(line.tokens[1].text.data(),
                                         size_t(lineEnd - line.tokens[1].text.data())),
                        object);
            hasShape = true;
        } else {
            IgnoreKey(line, where);
        }
    }
    if (!hasShape)
        diag_.Error(typeLine, typeLine.Key(),
                    block +
                        " is a mesh without a path (expected a FILE line, or the path on "
                        "the type line)");
    closeFrame();
    RequireKeys(objectKeys, {"material"}, header, block);
    if (object.frames.empty())
        diag_.Error(header, header.Key(),
                    block + (TextEditionHasFrames()
                                 ? " has no frames (expected 'frame 0' with TRANS, ROTAT and "
                                   "SCALE)"
                                 : " has no TRANS, ROTAT and SCALE"));
    scene_.objects.push_back(std::move(object));
    objectSources_.push_back(std::move(source));
}

}  // namespace aperture
