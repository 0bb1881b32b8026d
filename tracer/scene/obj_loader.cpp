#include "tracer/scene/obj_loader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>

#include "tracer/scene/parser.h"
#include "tracer/scene/tokenizer.h"

namespace aperture {
namespace {

struct ObjToken {
    std::string_view text;
    int line = 0;
    int column = 0;
};

bool IsSpace(char c) {
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

// Statements of the OBJ specification that describe free-form geometry or rendering
// attributes: valid, but nothing Aperture draws, so each gets one warning.
constexpr std::string_view kUnsupportedStatements[] = {
    "vp",     "cstype",     "deg",       "bmat",     "step",     "curv", "curv2",
    "surf",   "parm",       "trim",      "hole",     "scrv",     "sp",   "end",
    "con",    "mg",         "bevel",     "c_interp", "d_interp", "lod",  "usemap",
    "maplib", "shadow_obj", "trace_obj", "ctech",    "stech"};
// Grouping and material statements: meaningless for one OBJECT with one scene material.
constexpr std::string_view kIgnoredStatements[] = {"mtllib", "usemtl", "o", "g", "s"};

template <size_t N>
bool Contains(const std::string_view (&list)[N], std::string_view key) {
    return std::find(std::begin(list), std::end(list), key) != std::end(list);
}

std::string Plural(size_t n, std::string_view noun) {
    if (n != 1 && noun == "vertex")
        return std::to_string(n) + " vertices";
    return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

// Rejects encodings the line parser would misread: UTF-16 (its NUL high bytes) and binary
// data (control bytes), naming where the first offending byte sits.
void CheckText(std::string_view text, Diagnostics& diag) {
    if (text.size() >= 2 &&
        ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF')))
        diag.Error(1, 1, "UTF-16 text (byte order mark): save the OBJ file as UTF-8 or ASCII");
    int line = 1, column = 1;
    for (size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '\n' || (c == '\r' && !(i + 1 < text.size() && text[i + 1] == '\n'))) {
            ++line;
            column = 1;
            continue;
        }
        if (c < 0x20 && c != '\t' && c != '\r' && c != '\v' && c != '\f') {
            // ASCII as UTF-16 puts a NUL beside every character.
            const bool utf16 =
                c == 0 && text.size() >= 4 &&
                ((text[1] == '\0' && text[3] == '\0') || (text[0] == '\0' && text[2] == '\0'));
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02x", c);
            diag.Error(
                line, column,
                utf16 ? std::string("UTF-16 text (NUL bytes): save the OBJ file as UTF-8 or ASCII")
                      : std::string("not a text OBJ file (control byte ") + hex + ")");
        }
        if ((c & 0xC0) != 0x80)
            ++column;  // count code points, as the scene parser does
    }
}

class ObjParser {
public:
    ObjParser(std::string_view text, const std::string& fileName, const ObjLoadOptions& options)
        : text_(text), diag_(fileName, options.strict) {}

    TriangleMesh Parse(std::vector<std::string>* warnings);

private:
    void Statement(const std::vector<ObjToken>& tokens);
    glm::vec3 ReadVec3(const std::vector<ObjToken>& tokens, size_t minValues, size_t maxValues,
                       const char* what);
    int ResolveIndex(const ObjToken& token, std::string_view digits, size_t count,
                     const char* what);
    void Face(const std::vector<ObjToken>& tokens);
    void AddTriangle(glm::uvec3 v, glm::ivec3 n, const ObjToken& at);

    std::string_view text_;
    Diagnostics diag_;
    TriangleMesh mesh_;
    size_t texcoords_ = 0;
    bool anyNormals_ = false;
    size_t faces_ = 0;
    size_t degenerate_ = 0;
    ObjToken firstDegenerate_;
    size_t linesAndPoints_ = 0;
    ObjToken firstLineOrPoint_;
    std::map<std::string, std::pair<size_t, ObjToken>> unsupported_;  // keyword -> count, first
    std::vector<glm::vec3> polygon_;                                  // scratch for n-gons
};

TriangleMesh ObjParser::Parse(std::vector<std::string>* warnings) {
    CheckText(text_, diag_);
    std::string_view text = text_;
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    std::vector<ObjToken> tokens;
    int lineNumber = 1;
    size_t i = 0;
    while (i <= text.size()) {
        // One physical line [i, end); the ending is \n, \r\n or a lone \r.
        size_t end = i;
        while (end < text.size() && text[end] != '\n' && text[end] != '\r')
            ++end;
        std::string_view line = text.substr(i, end - i);
        if (const size_t hash = line.find('#'); hash != std::string_view::npos)
            line = line.substr(0, hash);
        // A trailing backslash continues the statement on the next line (OBJ spec).
        size_t last = line.size();
        while (last > 0 && IsSpace(line[last - 1]))
            --last;
        const bool continues = last > 0 && line[last - 1] == '\\';
        if (continues)
            line = line.substr(0, last - 1);
        int column = 1;
        for (size_t k = 0; k < line.size();) {
            if (IsSpace(line[k])) {
                ++k;
                ++column;
                continue;
            }
            const size_t start = k;
            const int startColumn = column;
            while (k < line.size() && !IsSpace(line[k])) {
                if ((static_cast<unsigned char>(line[k]) & 0xC0) != 0x80)
                    ++column;
                ++k;
            }
            tokens.push_back({line.substr(start, k - start), lineNumber, startColumn});
        }
        if (!continues || end >= text.size()) {
            if (!tokens.empty())
                Statement(tokens);
            tokens.clear();
        }
        if (end >= text.size())
            break;
        i = end + ((text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n') ? 2 : 1);
        ++lineNumber;
    }

    if (linesAndPoints_ > 0)
        diag_.Warn(firstLineOrPoint_.line, firstLineOrPoint_.column,
                   Plural(linesAndPoints_, "line or point element") +
                       " ignored (Aperture renders only faces); the first is here");
    for (const auto& [key, entry] : unsupported_)
        diag_.Warn(entry.second.line, entry.second.column,
                   "unsupported OBJ statement " + Quoted(key) + " ignored (" +
                       Plural(entry.first, "occurrence") + ")");
    if (faces_ == 0)
        diag_.Error(1, 1, "the OBJ file has no faces ('f' elements): nothing to render");
    if (mesh_.triangles.empty())
        diag_.Error(firstDegenerate_.line, firstDegenerate_.column,
                    "every triangle of the OBJ file is degenerate (zero area): nothing to render");
    if (degenerate_ > 0)
        diag_.Warn(firstDegenerate_.line, firstDegenerate_.column,
                   Plural(degenerate_, "degenerate triangle") +
                       " (zero area) dropped; the first is in this face");
    if (!anyNormals_)
        mesh_.triangleNormals.clear();
    if (warnings) {
        for (std::string& w : diag_.TakeWarnings())
            warnings->push_back(std::move(w));
    }
    return std::move(mesh_);
}

void ObjParser::Statement(const std::vector<ObjToken>& tokens) {
    const std::string_view key = tokens[0].text;
    if (key == "v") {
        // x y z, optionally w or the r g b of vertex colours (both ignored).
        mesh_.positions.push_back(ReadVec3(tokens, 3, 7, "vertex"));
    } else if (key == "vn") {
        const glm::vec3 n = ReadVec3(tokens, 3, 3, "normal");
        const float len = glm::length(n);
        mesh_.normals.push_back(len > 0.0f ? n / len : n);
    } else if (key == "vt") {
        ReadVec3(tokens, 1, 3, "texture coordinate");
        ++texcoords_;
    } else if (key == "f") {
        Face(tokens);
    } else if (key == "l" || key == "p") {
        if (linesAndPoints_++ == 0)
            firstLineOrPoint_ = tokens[0];
    } else if (Contains(kIgnoredStatements, key)) {
        // Quietly: every exporter writes them.
    } else {
        auto [it, inserted] = unsupported_.try_emplace(std::string(key), 0, tokens[0]);
        ++it->second.first;
    }
}

glm::vec3 ObjParser::ReadVec3(const std::vector<ObjToken>& tokens, size_t minValues,
                              size_t maxValues, const char* what) {
    const size_t values = tokens.size() - 1;
    if (values < minValues)
        diag_.Error(tokens[0].line, tokens[0].column,
                    std::string("a ") + what + " needs " + std::to_string(minValues) +
                        (minValues == 1 ? " value" : " values") + ", found " +
                        std::to_string(values));
    if (values > maxValues)
        diag_.Error(tokens[maxValues + 1].line, tokens[maxValues + 1].column,
                    std::string("unexpected value ") + Quoted(tokens[maxValues + 1].text) +
                        " after the " + what + " (at most " + std::to_string(maxValues) + ")");
    glm::vec3 v(0.0f);
    for (size_t k = 1; k < tokens.size(); ++k) {
        const std::optional<double> x = ParseReal(tokens[k].text);
        if (!x)
            diag_.Error(tokens[k].line, tokens[k].column,
                        "malformed number " + Quoted(tokens[k].text) + " in " + what);
        if (k <= 3)
            v[int(k - 1)] = float(*x);
    }
    return v;
}

// 1-based index, or negative relative to the elements defined so far; returns 0-based.
int ObjParser::ResolveIndex(const ObjToken& token, std::string_view digits, size_t count,
                            const char* what) {
    long long value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
        diag_.Error(token.line, token.column,
                    "malformed face corner " + Quoted(token.text) +
                        " (expected v, v/vt, v//vn or v/vt/vn)");
    if (value == 0)
        diag_.Error(
            token.line, token.column,
            std::string(what) + " index 0 in " + Quoted(token.text) + " (OBJ indices start at 1)");
    const long long resolved = value > 0 ? value - 1 : (long long)count + value;
    if (resolved < 0 || resolved >= (long long)count)
        diag_.Error(token.line, token.column,
                    std::string(what) + " index " + std::to_string(value) + " in " +
                        Quoted(token.text) + " is out of range (" + Plural(count, what) +
                        " defined so far)");
    return int(resolved);
}

void ObjParser::Face(const std::vector<ObjToken>& tokens) {
    const size_t corners = tokens.size() - 1;
    if (corners < 3)
        diag_.Error(tokens[0].line, tokens[0].column,
                    "a face needs at least 3 vertices, found " + std::to_string(corners));
    ++faces_;
    std::vector<int> v(corners), n(corners, -1);
    bool allNormals = true;
    for (size_t k = 0; k < corners; ++k) {
        const ObjToken& t = tokens[k + 1];
        const std::string_view s = t.text;
        const size_t slash1 = s.find('/');
        const std::string_view vPart = s.substr(0, slash1);
        v[k] = ResolveIndex(t, vPart, mesh_.positions.size(), "vertex");
        if (slash1 == std::string_view::npos) {
            allNormals = false;
            continue;
        }
        const size_t slash2 = s.find('/', slash1 + 1);
        const std::string_view vtPart =
            s.substr(slash1 + 1, slash2 == std::string_view::npos ? std::string_view::npos
                                                                  : slash2 - slash1 - 1);
        if (!vtPart.empty())
            ResolveIndex(t, vtPart, texcoords_, "texture coordinate");
        if (slash2 == std::string_view::npos) {
            allNormals = false;
            continue;
        }
        const std::string_view vnPart = s.substr(slash2 + 1);
        if (vnPart.find('/') != std::string_view::npos || (vnPart.empty() && vtPart.empty()))
            diag_.Error(
                t.line, t.column,
                "malformed face corner " + Quoted(s) + " (expected v, v/vt, v//vn or v/vt/vn)");
        if (vnPart.empty()) {
            allNormals = false;
            continue;
        }
        n[k] = ResolveIndex(t, vnPart, mesh_.normals.size(), "normal");
    }
    // Shading normals only where every corner has one; a partial set interpolates nothing sane.
    if (!allNormals)
        std::fill(n.begin(), n.end(), -1);
    const ObjToken& at = tokens[1];
    if (corners == 3) {
        AddTriangle({v[0], v[1], v[2]}, {n[0], n[1], n[2]}, at);
        return;
    }
    polygon_.clear();
    for (int index : v)
        polygon_.push_back(mesh_.positions[size_t(index)]);
    for (const glm::uvec3& t : TriangulatePolygon(polygon_))
        AddTriangle({v[t.x], v[t.y], v[t.z]}, {n[t.x], n[t.y], n[t.z]}, at);
}

void ObjParser::AddTriangle(glm::uvec3 v, glm::ivec3 n, const ObjToken& at) {
    // Zero area in double precision (repeated or collinear vertices): no ray can hit it, and
    // its normal is undefined. Near-degenerate slivers stay: dropping them could open holes.
    const glm::dvec3 a(mesh_.positions[v.x]), b(mesh_.positions[v.y]), c(mesh_.positions[v.z]);
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const double cross2 = glm::dot(glm::cross(e1, e2), glm::cross(e1, e2));
    if (!(cross2 > 1e-24 * glm::dot(e1, e1) * glm::dot(e2, e2))) {
        if (degenerate_++ == 0)
            firstDegenerate_ = at;
        return;
    }
    mesh_.triangles.push_back(v);
    mesh_.triangleNormals.push_back(n);
    if (n.x >= 0)
        anyNormals_ = true;
}

// Signed double area of the 2D triangle (a, b, c): positive when counter-clockwise.
double Orient(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

}  // namespace

std::vector<glm::uvec3> TriangulatePolygon(const std::vector<glm::vec3>& polygon) {
    const size_t n = polygon.size();
    std::vector<glm::uvec3> out;
    if (n < 3)
        return out;
    // Newell's normal is robust for non-planar and concave polygons; project onto the plane
    // of its dominant axis, oriented so the polygon runs counter-clockwise there.
    glm::dvec3 normal(0.0);
    for (size_t i = 0; i < n; ++i) {
        const glm::dvec3 p(polygon[i]), q(polygon[(i + 1) % n]);
        normal += glm::dvec3((p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x),
                             (p.x - q.x) * (p.y + q.y));
    }
    const glm::dvec3 an = glm::abs(normal);
    const int axis = an.x >= an.y && an.x >= an.z ? 0 : (an.y >= an.z ? 1 : 2);
    int u = (axis + 1) % 3, w = (axis + 2) % 3;
    if (normal[axis] < 0.0)
        std::swap(u, w);
    std::vector<glm::dvec2> p(n);
    for (size_t i = 0; i < n; ++i)
        p[i] = {polygon[i][u], polygon[i][w]};

    std::vector<uint32_t> rest(n);
    for (size_t i = 0; i < n; ++i)
        rest[i] = uint32_t(i);
    while (rest.size() > 3) {
        const size_t m = rest.size();
        size_t ear = m;
        for (size_t k = 0; k < m && ear == m; ++k) {
            const uint32_t a = rest[(k + m - 1) % m], b = rest[k], c = rest[(k + 1) % m];
            if (Orient(p[a], p[b], p[c]) <= 0.0)
                continue;  // reflex or straight corner
            bool empty = true;
            for (size_t j = 0; j < m && empty; ++j) {
                const uint32_t q = rest[j];
                if (q == a || q == b || q == c || p[q] == p[a] || p[q] == p[b] || p[q] == p[c])
                    continue;
                // Inside or on the boundary: clipping would cut through the polygon.
                empty = !(Orient(p[a], p[b], p[q]) >= 0.0 && Orient(p[b], p[c], p[q]) >= 0.0 &&
                          Orient(p[c], p[a], p[q]) >= 0.0);
            }
            if (empty)
                ear = k;
        }
        // No ear: the polygon is degenerate or self-intersecting; clip the first corner so the
        // loop ends (the degenerate pieces are dropped later).
        if (ear == m)
            ear = 0;
        out.push_back({rest[(ear + m - 1) % m], rest[ear], rest[(ear + 1) % m]});
        rest.erase(rest.begin() + long(ear));
    }
    out.push_back({rest[0], rest[1], rest[2]});
    return out;
}

TriangleMesh ParseObjText(std::string_view text, const std::string& fileName,
                          std::vector<std::string>* warnings, const ObjLoadOptions& options) {
    return ObjParser(text, fileName, options).Parse(warnings);
}

TriangleMesh LoadObj(const std::string& path, std::vector<std::string>* warnings,
                     const ObjLoadOptions& options) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in)
        throw SceneError(FormatDiagnostic(
            path, 1, 1, "error", std::string("cannot open the OBJ file: ") + std::strerror(errno)));
    // One read of the whole file: meshes of a million triangles are tens of megabytes.
    std::string text(size_t(in.tellg()), '\0');
    in.seekg(0);
    in.read(text.data(), std::streamsize(text.size()));
    if (!in)
        throw SceneError(FormatDiagnostic(path, 1, 1, "error", "cannot read the OBJ file"));
    return ParseObjText(text, path, warnings, options);
}

}  // namespace aperture
