#include "converters/obj_reader.h"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace aperture {

namespace {

[[noreturn]] void Fail(const std::string& name, int line, const std::string& message) {
    throw std::runtime_error(name + ":" + std::to_string(line) + ": error: " + message);
}

float ParseFloat(const std::string& token, const std::string& name, int line) {
    float v = 0.0f;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || end != token.data() + token.size()) {
        Fail(name, line, "malformed number '" + token + "'");
    }
    return v;
}

// "7", "7/1", "7//3", "-1/2/3": the position index, 1-based or negative (relative to the end).
int ParseVertexRef(const std::string& token, int vertexCount, const std::string& name, int line) {
    const std::string first = token.substr(0, token.find('/'));
    int index = 0;
    const auto [end, ec] = std::from_chars(first.data(), first.data() + first.size(), index);
    if (ec != std::errc() || end != first.data() + first.size() || index == 0) {
        Fail(name, line, "malformed vertex reference '" + token + "'");
    }
    const int zeroBased = index > 0 ? index - 1 : vertexCount + index;
    if (zeroBased < 0 || zeroBased >= vertexCount) {
        Fail(name, line,
             "vertex reference '" + token + "' is out of range (" + std::to_string(vertexCount) +
                 " vertices so far)");
    }
    return zeroBased;
}

}  // namespace

ObjMesh ParseObj(const std::string& text, const std::string& name) {
    ObjMesh mesh;
    std::istringstream in(text);
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        if (const size_t hash = line.find('#'); hash != std::string::npos)
            line.resize(hash);
        std::istringstream tokens(line);
        std::string keyword;
        if (!(tokens >> keyword))
            continue;
        if (keyword == "v") {
            glm::vec3 p;
            for (int i = 0; i < 3; ++i) {
                std::string t;
                if (!(tokens >> t))
                    Fail(name, lineNumber, "a vertex needs three coordinates");
                p[i] = ParseFloat(t, name, lineNumber);
            }
            mesh.positions.push_back(p);
        } else if (keyword == "f") {
            std::vector<int> face;
            for (std::string t; tokens >> t;) {
                face.push_back(ParseVertexRef(t, int(mesh.positions.size()), name, lineNumber));
            }
            if (face.size() < 3)
                Fail(name, lineNumber, "a face needs at least three vertices");
            for (size_t i = 1; i + 1 < face.size(); ++i) {
                mesh.triangles.push_back({face[0], face[i], face[i + 1]});
            }
        }
        // vn, vt, g, o, s, usemtl, mtllib, l, p: nothing the converters need.
    }
    if (mesh.triangles.empty())
        Fail(name, lineNumber, "no faces");
    return mesh;
}

ObjMesh ReadObj(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file)
        throw std::runtime_error(path + ": error: cannot read the OBJ file");
    std::ostringstream text;
    text << file.rdbuf();
    return ParseObj(text.str(), path);
}

}  // namespace aperture
