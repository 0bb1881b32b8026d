#include "tracer/scene/mesh_path_resolver.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace aperture {
namespace {

namespace fs = std::filesystem;

std::string Lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return out;
}

bool IsFile(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

// "C:\a\b.obj" -> {"a", "b.obj"}; "../scenes/b.obj" -> {"scenes", "b.obj"}: the parts that
// may name folders near the scene.
std::vector<std::string> RelativeParts(const std::string& slashed) {
    std::string rest = slashed;
    if (rest.size() >= 2 && rest[1] == ':' && std::isalpha(static_cast<unsigned char>(rest[0])))
        rest = rest.substr(2);
    std::vector<std::string> parts;
    size_t start = 0;
    while (start <= rest.size()) {
        const size_t slash = std::min(rest.find('/', start), rest.size());
        const std::string part = rest.substr(start, slash - start);
        if (!part.empty() && part != "." && part != "..")
            parts.push_back(part);
        start = slash + 1;
    }
    return parts;
}

}  // namespace

std::string DescribeMeshSearch(const MeshLookup& lookup) {
    if (lookup.tried.empty())
        return "nowhere";
    std::string text = "'" + lookup.tried.front() + "'";
    if (lookup.tried.size() > 1)
        text += " and " + std::to_string(lookup.tried.size() - 1) +
                " more places near the scene: its trailing folders, then its base name beside "
                "the scene and in meshes/, models/, obj/, objs/, data/, resources/, assets/ "
                "and scenes/ there and one folder up";
    return text;
}

bool HasMeshExtension(std::string_view path) {
    const std::string lower = Lower(path);
    for (std::string_view ext : {".obj", ".gltf", ".glb"})
        if (lower.size() > ext.size() &&
            lower.compare(lower.size() - ext.size(), ext.size(), ext) == 0)
            return true;
    return false;
}

MeshLookup FindMeshFile(std::string_view written, const std::string& sceneDir) {
    std::string slashed(written);
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    const fs::path base = sceneDir.empty() ? fs::path(".") : fs::path(sceneDir);
    MeshLookup lookup;
    const auto attempt = [&](const fs::path& candidate, std::string how) {
        if (lookup.found)
            return;
        const std::string text = candidate.lexically_normal().generic_string();
        if (std::find(lookup.tried.begin(), lookup.tried.end(), text) != lookup.tried.end())
            return;
        lookup.tried.push_back(text);
        if (IsFile(candidate)) {
            lookup.found = true;
            lookup.path = text;
            lookup.how = std::move(how);
        }
    };
    const bool windowsAbsolute = slashed.size() >= 2 && slashed[1] == ':';
    const fs::path asWritten(slashed);
    if (windowsAbsolute)
        ;  // another machine's drive: only its trailing parts can be here
    else if (asWritten.is_absolute())
        attempt(asWritten, "");
    else
        attempt(sceneDir.empty() ? asWritten : base / asWritten, "");

    const std::vector<std::string> parts = RelativeParts(slashed);
    // At most the last three parts: deeper tails of another machine's absolute path
    // (Users/NAME/Documents/...) name no folder near a scene.
    for (size_t first = parts.size() > 3 ? parts.size() - 3 : 0; first + 1 < parts.size();
         ++first) {
        fs::path tail;
        for (size_t k = first; k < parts.size(); ++k)
            tail /= parts[k];
        attempt(base / tail, "as " + tail.generic_string() + " in the scene's folder");
        attempt(base / ".." / tail, "as " + tail.generic_string() + " beside the scene's folder");
    }
    if (!parts.empty()) {
        const std::string& name = parts.back();
        attempt(base / name, "by its base name beside the scene");
        for (const char* folder :
             {"meshes", "models", "obj", "objs", "data", "resources", "assets", "scenes"}) {
            attempt(base / folder / name, "by its base name in " + std::string(folder) + "/");
            attempt(base / ".." / folder / name,
                    "by its base name in ../" + std::string(folder) + "/");
        }
    }
    if (!lookup.found && !lookup.tried.empty())
        lookup.path = lookup.tried.front();
    return lookup;
}

}  // namespace aperture
