#include "tracer/scene/parser.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tracer/scene/json_scene_reader.h"
#include "tracer/scene/scene_parser.h"
#include "tracer/scene/tolerant_numbers.h"
#include "tracer/util/did_you_mean.h"

namespace aperture {
namespace {

// Other forks' names for focal distance and aperture (scenes-upstream/README.md): they get a
// warning that names the two keys Aperture reads, so a user can rename them.
constexpr std::string_view kForkDofKeys[] = {"APERTURE", "FOCAL",    "FOCALLEN", "FOCALLENGTH",
                                             "APER",     "APTR",     "FOCL",     "DOFL",
                                             "DOFR",     "DOF_DIST", "DOF_APER"};
// Other known fork extensions (path depth, textures, bump maps, motion blur).
constexpr std::string_view kForkKeys[] = {"DEPTH",        "DIFFCOE", "MAP",     "BUMP",
                                          "BUMPMATERIAL", "TEXTURE", "texture", "MBV"};

template <size_t N>
bool Contains(const std::string_view (&list)[N], std::string_view key) {
    for (std::string_view k : list)
        if (k == key)
            return true;
    return false;
}

// "MATERIAL 3" -> "MATERIAL blocks", "frame 0 of OBJECT 2" -> "OBJECT frames": where a
// repeated warning occurs, for its note.
std::string BlockKind(std::string_view block) {
    const bool frame = block.rfind("frame ", 0) == 0;
    for (std::string_view kind : {"MATERIAL", "CAMERA", "OBJECT"})
        if (block.find(kind) != std::string_view::npos)
            return std::string(kind) + (frame ? " frames" : " blocks");
    return std::string(block);
}

std::string Count(int n, std::string_view noun) {
    return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

}  // namespace

SceneParser::SceneParser(std::string_view text, const std::string& fileName,
                         const std::string& baseDir, const ParseOptions& options, Edition edition)
    : diag_(fileName, options.strict), edition_(edition), baseDir_(baseDir) {
    lines_ = TokenizeSceneText(text, fileName);
    scene_.path = fileName;
}

bool SceneParser::IsBlockHeader(size_t i) const {
    const std::string_view key = lines_[i].Key().text;
    // `MATERIAL 4` followed by TRANS, ROTAT, SCALE or frame is an object's material line
    // written in capitals (a 2017 fork), not a block.
    if (key == "MATERIAL" && i + 1 < lines_.size()) {
        const std::string_view next = lines_[i + 1].Key().text;
        if (next == "TRANS" || next == "ROTAT" || next == "SCALE" || next == "frame")
            return false;
    }
    if (key == "MATERIAL" || key == "CAMERA" || key == "OBJECT")
        return true;
    // pr18's top-level `TEXTURE <id>` block holds a FILE line; pr10 and pr19 use `TEXTURE x` as
    // a key inside MATERIAL blocks. A block ends only at the next header, so the FILE line that
    // follows is what tells the two apart.
    return key == "TEXTURE" && i + 1 < lines_.size() && lines_[i + 1].Key().text == "FILE";
}

size_t SceneParser::BlockEnd(size_t begin) const {
    size_t end = begin + 1;
    while (end < lines_.size() && !IsBlockHeader(end))
        ++end;
    return end;
}

Scene SceneParser::Parse() {
    size_t i = 0;
    // Lines before the first block: the base code ignored them; say so.
    for (; i < lines_.size() && !IsBlockHeader(i); ++i)
        diag_.Warn(lines_[i], lines_[i].Key(),
                   "unexpected line " + Quoted(lines_[i].Key().text) +
                       " outside any block (expected MATERIAL, CAMERA or OBJECT); ignored",
                   {"outside-block", "lines outside any block ignored"});
    while (i < lines_.size()) {
        const size_t end = BlockEnd(i);
        const std::string_view key = lines_[i].Key().text;
        if (key == "MATERIAL") {
            ParseMaterial(i, end);
        } else if (key == "CAMERA") {
            ParseCamera(i, end);
        } else if (key == "OBJECT") {
            ParseObject(i, end);
        } else {  // TEXTURE block: one warning for the whole block
            diag_.Warn(lines_[i], lines_[i].Key(),
                       "TEXTURE blocks (a fork's texture extension) are not supported; block "
                       "ignored",
                       {"texture-block", "TEXTURE blocks ignored"});
        }
        i = end;
    }
    CheckScene();
    scene_.warnings = diag_.TakeWarnings(&scene_.repeatedWarnings);
    for (std::string& note : diag_.TakeNotes())
        scene_.notes.push_back(std::move(note));
    return std::move(scene_);
}

void SceneParser::CheckScene() {
    if (lines_.empty())
        diag_.Error(1, 1, "empty scene file (no CAMERA block)");
    // A file that cannot render anyway reports its first error in file order.
    if ((cameraLine_ == 0 || scene_.objects.empty()) && !unreadableMaterials_.empty())
        throw SceneError(unreadableMaterials_.begin()->second);
    if (cameraLine_ == 0)
        diag_.Error(1, 1, "no CAMERA block in the scene");
    if (scene_.objects.empty())
        diag_.Error(1, 1, "no OBJECT blocks in the scene");
    const int materialCount = int(scene_.materials.size());
    const int cameraFrames = int(scene_.camera.frames.size());
    for (const auto& [id, error] : unreadableMaterials_) {
        bool used = false;
        for (const Object& object : scene_.objects)
            used |= object.material == id;
        const SourceLoc& loc = scene_.materials[size_t(id)].loc;
        if (!used)
            diag_.Warn(loc.line, loc.column,
                       "MATERIAL " + std::to_string(id) +
                           " cannot be read, but no object uses it; ignored (" + error + ")");
    }
    for (size_t k = 0; k < scene_.objects.size(); ++k) {
        const Object& object = scene_.objects[k];
        const ObjectSource& source = objectSources_[k];
        if (object.material < 0 || object.material >= materialCount) {
            const std::string problem =
                "material " + std::to_string(object.material) +
                " does not exist (the scene defines " + Count(materialCount, "material") +
                (materialCount > 0 ? ", ids 0 to " + std::to_string(materialCount - 1) + ")" : ")");
            if (materialCount == 0)
                diag_.Error(source.material.line, source.material.valueColumn, problem);
            // `material -1` (pr6) meant "no material" to its author; the nearest id is the
            // one choice that renders something.
            const int nearest = object.material < 0 ? 0 : materialCount - 1;
            diag_.Tolerate(source.material.line, source.material.valueColumn, problem,
                           "used material " + std::to_string(nearest) + ", the nearest id",
                           {"material-id", "missing material ids replaced by the nearest"});
            scene_.objects[k].material = nearest;
        }
        if (const auto bad = unreadableMaterials_.find(scene_.objects[k].material);
            bad != unreadableMaterials_.end())
            throw SceneError(bad->second + "\n" +
                             FormatDiagnostic(diag_.file(), object.loc.line, object.loc.column,
                                              "note",
                                              "the material of OBJECT " + std::to_string(k)));
        if (int(object.frames.size()) > cameraFrames)
            diag_.Warn(source.frames[cameraFrames].line, source.frames[cameraFrames].keyColumn,
                       "OBJECT " + std::to_string(k) + " has " +
                           Count(int(object.frames.size()), "frame") + " but the camera has " +
                           std::to_string(cameraFrames) + "; frames from " +
                           std::to_string(cameraFrames) + " on are never rendered");
    }
}

std::optional<int> SceneParser::ReadHeaderId(const Line& header, std::string_view what,
                                             int expected) {
    const std::string key(header.Key().text);
    if (header.tokens.size() < 2)
        diag_.Error(
            header, header.Key(),
            "missing id for " + key + " (expected " + key + " " + std::to_string(expected) + ")");
    const Token& token = header.tokens[1];
    const std::optional<int> id = ParseInt(token.text);
    if (!id)
        diag_.Error(header, token,
                    "malformed " + std::string(what) + " " + Quoted(token.text) + " for " + key +
                        " (expected an integer)");
    if (*id != expected) {
        // The base code printed "ID does not match" and skipped the header, so the block's
        // lines fell to its top-level loop and were ignored (one fork defines MATERIAL 9 twice).
        diag_.Tolerate(header, token,
                       key + " " + std::to_string(*id) + " out of order (expected " + key + " " +
                           std::to_string(expected) + "; ids count 0, 1, 2, ... in file order)",
                       "block ignored, as the base code did");
        return std::nullopt;
    }
    WarnExtraTokens(header, 2);
    return *id;
}

std::array<double, 3> SceneParser::ReadReals(const Line& line, int count,
                                             std::array<Token, 3>* tokens) {
    const std::string key(line.Key().text);
    const std::string expected = "expected " + Count(count, "number");
    const ValueTokens split = SplitValueTokens(line);
    if (split.firstCommaColumn != 0) {
        const Token* withComma = nullptr;
        for (size_t k = 1; k < line.tokens.size() && !withComma; ++k)
            if (line.tokens[k].text.find(',') != std::string_view::npos)
                withComma = &line.tokens[k];
        diag_.Tolerate(
            line, *withComma,
            "malformed number " + Quoted(withComma->text) + " for " + key + " (" + expected + ")",
            "commas read as separators", {"commas", "commas between values read as separators"});
    }
    const std::vector<Token>& values = split.values;
    if (int(values.size()) < count)
        diag_.Error(line, line.Key(),
                    "missing value for " + key + " (" + expected + ", found " +
                        std::to_string(values.size()) + ")");
    std::array<double, 3> result{};
    for (int k = 0; k < count; ++k) {
        const Token& token = values[size_t(k)];
        if (tokens)
            (*tokens)[size_t(k)] = token;
        std::optional<double> v = ParseReal(token.text);
        const std::string problem =
            "malformed number " + Quoted(token.text) + " for " + key + " (" + expected + ")";
        if (!v) {
            v = ParseDoubledPoint(token.text);
            if (!v)
                diag_.Error(line, token, problem);
            char read[32];
            std::snprintf(read, sizeof read, "%g", *v);
            diag_.Tolerate(
                line, token, problem,
                std::string("read as ") + read + ", what atof (the base code's reader) made of it");
        }
        result[size_t(k)] = *v;
    }
    if (values.size() > size_t(count)) {
        std::string extra;
        for (size_t k = size_t(count); k < values.size(); ++k)
            extra += (k > size_t(count) ? " " : "") + std::string(values[k].text);
        diag_.Warn(line, values[size_t(count)],
                   "extra tokens after " + key + " ignored: " + Quoted(extra),
                   {"extra-tokens:" + key, "extra tokens after " + key + " ignored"});
    }
    return result;
}

glm::vec3 SceneParser::ReadVec3(const Line& line) {
    const std::array<double, 3> v = ReadReals(line, 3);
    return glm::vec3(float(v[0]), float(v[1]), float(v[2]));
}

float SceneParser::ReadReal(const Line& line) {
    return float(ReadReals(line, 1)[0]);
}

std::array<int, 2> SceneParser::ReadInts(const Line& line, int count, std::string_view expected) {
    const std::string key(line.Key().text);
    if (int(line.tokens.size()) - 1 < count)
        diag_.Error(line, line.Key(),
                    "missing value for " + key + " (expected " + std::string(expected) + ")");
    std::array<int, 2> values{};
    for (int k = 0; k < count; ++k) {
        const Token& token = line.tokens[1 + k];
        const std::optional<int> v = ParseInt(token.text);
        if (!v)
            diag_.Error(line, token,
                        "malformed integer " + Quoted(token.text) + " for " + key + " (expected " +
                            std::string(expected) + ")");
        values[k] = *v;
    }
    WarnExtraTokens(line, 1 + count);
    return values;
}

void SceneParser::WarnExtraTokens(const Line& line, size_t used) {
    if (line.tokens.size() <= used)
        return;
    std::string extra;
    for (size_t k = used; k < line.tokens.size(); ++k) {
        if (k > used)
            extra += ' ';
        extra += line.tokens[k].text;
    }
    const std::string key(line.Key().text);
    diag_.Warn(line, line.tokens[used], "extra tokens after " + key + " ignored: " + Quoted(extra),
               {"extra-tokens:" + key, "extra tokens after " + key + " ignored"});
}

void SceneParser::MarkSeen(KeySet& seen, const Line& line, std::string_view key,
                           std::string_view block) {
    const auto it = seen.find(key);
    if (it != seen.end())
        diag_.Error(line, line.Key(),
                    "duplicate " + std::string(line.Key().text) + " in " + std::string(block) +
                        " (" + std::string(key) + " already given at line " +
                        std::to_string(it->second.line) + ")");
    const int valueColumn = line.tokens.size() > 1 ? line.tokens[1].column : line.Key().column;
    seen.emplace(std::string(key), KeyUse{line.number, line.Key().column, valueColumn});
}

void SceneParser::RequireKeys(const KeySet& seen, std::initializer_list<const char*> keys,
                              const Line& header, std::string_view block) {
    for (const char* key : keys)
        if (seen.find(std::string_view(key)) == seen.end())
            diag_.Error(header, header.Key(), std::string(block) + " is missing " + key);
}

void SceneParser::IgnoreKey(const Line& line, std::string_view block,
                            const std::vector<std::string>& known) {
    const std::string key(line.Key().text);
    const std::string where = " in " + std::string(block);
    const std::string kind = BlockKind(block);
    const WarningKind repeats{"ignored:" + key + ":" + kind,
                              Quoted(key) + " in " + kind + " ignored"};
    if (Contains(kForkDofKeys, key))
        diag_.Warn(line, line.Key(),
                   Quoted(key) + where +
                       " is another fork's depth-of-field key and is ignored; the supported "
                       "keys are DOF (focal distance) and APERATURE (aperture)",
                   repeats);
    else if (Contains(kForkKeys, key))
        diag_.Warn(line, line.Key(),
                   Quoted(key) + where + " (a fork's extension) is not supported and ignored",
                   repeats);
    else
        diag_.Warn(line, line.Key(),
                   "unknown key " + Quoted(key) + where + DidYouMean(key, known) + "; ignored",
                   repeats);
}

Scene ParseSceneText(std::string_view text, const std::string& fileName, const std::string& baseDir,
                     const ParseOptions& options) {
    EditionGuess guess = DetectEdition(text, fileName);
    std::string note = guess.reason;
    if (options.edition) {
        note = "--edition " + std::string(EditionName(*options.edition)) + ": read as " +
               EditionTitle(*options.edition) + " (detection alone: " + guess.reason + ")";
        guess = {*options.edition, note, true};
    }
    Scene scene;
    if (guess.edition == Edition::Json) {
        scene = ReadJsonScene(text, fileName, baseDir, options);
    } else {
        SceneParser parser(text, fileName, baseDir, options, guess.edition);
        scene = parser.Parse();
    }
    scene.notes.insert(scene.notes.begin(), fileName + ": note: " + note);
    return scene;
}

Scene LoadScene(const std::string& path, const ParseOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int err = errno;
        throw SceneError(FormatDiagnostic(
            path, 1, 1, "error",
            "cannot open scene file " + Quoted(path) + " (" + std::strerror(err) + ")"));
    }
    if (std::filesystem::is_directory(path))
        throw SceneError(
            FormatDiagnostic(path, 1, 1, "error",
                             "cannot read scene file " + Quoted(path) + " (it is a directory)"));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    const std::string baseDir = std::filesystem::path(path).parent_path().string();
    return ParseSceneText(text, path, baseDir, options);
}

}  // namespace aperture
