// Every messy-file case the OBJ loader accepts or rejects, each with the exact location of
// its diagnostic.
#include "tracer/scene/obj_loader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tracer/scene/parser.h"

namespace aperture {
namespace {

TriangleMesh Parse(std::string_view text, std::vector<std::string>* warnings = nullptr,
                   bool strict = false) {
    return ParseObjText(text, "m.obj", warnings, ObjLoadOptions{.strict = strict});
}

// The error message of parsing `text`, or "" when it parses.
std::string ErrorOf(std::string_view text) {
    try {
        Parse(text);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

double TriangleArea(const std::vector<glm::vec3>& p, glm::uvec3 t, glm::dvec3* normal = nullptr) {
    const glm::dvec3 c = glm::cross(glm::dvec3(p[t.y] - p[t.x]), glm::dvec3(p[t.z] - p[t.x]));
    if (normal)
        *normal = c;
    return 0.5 * glm::length(c);
}

const char* const kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST(ObjLoader, ReadsATriangle) {
    std::vector<std::string> warnings;
    const TriangleMesh m = Parse(kTriangle, &warnings);
    ASSERT_EQ(m.positions.size(), 3u);
    ASSERT_EQ(m.triangles.size(), 1u);
    EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(m.positions[1], glm::vec3(1, 0, 0));
    EXPECT_FALSE(m.HasNormals());  // no vn: the renderer uses geometric normals
    EXPECT_TRUE(warnings.empty());
}

TEST(ObjLoader, QuadsAndConvexPolygonsBecomeNMinusTwoTriangles) {
    const TriangleMesh quad = Parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    ASSERT_EQ(quad.triangles.size(), 2u);
    double area = 0.0;
    for (glm::uvec3 t : quad.triangles) {
        glm::dvec3 n;
        area += TriangleArea(quad.positions, t, &n);
        EXPECT_GT(n.z, 0.0);  // the polygon's counter-clockwise winding is kept
    }
    EXPECT_DOUBLE_EQ(area, 1.0);
    const TriangleMesh hexagon =
        Parse("v 2 0 0\nv 1 1.7 0\nv -1 1.7 0\nv -2 0 0\nv -1 -1.7 0\nv 1 -1.7 0\nf 1 2 3 4 5 6\n");
    EXPECT_EQ(hexagon.triangles.size(), 4u);
}

// A concave polygon in a tilted plane: a fan from the first vertex would cover area outside
// it; ear clipping covers exactly its area, every piece facing the polygon's way.
TEST(ObjLoader, ConcavePolygonsAreTriangulatedInTheirPlane) {
    // An arrow (concave at vertex 1), then rotated out of the xy plane.
    const std::vector<glm::vec2> flat = {{0, 0}, {2, 1}, {0, 2}, {4, 1}};  // reflex at (2,1)
    const std::vector<glm::vec2> ell = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
    for (const auto* shape : {&flat, &ell}) {
        // Shoelace area of the polygon, counter-clockwise positive.
        double shoelace = 0.0;
        for (size_t i = 0; i < shape->size(); ++i) {
            const glm::vec2 a = (*shape)[i], b = (*shape)[(i + 1) % shape->size()];
            shoelace += 0.5 * (double(a.x) * b.y - double(b.x) * a.y);
        }
        for (bool reversed : {false, true}) {
            std::string text;
            const glm::vec3 ex = glm::normalize(glm::vec3(1, 1, 0)),
                            ey = glm::normalize(glm::vec3(-1, 1, 2));
            for (glm::vec2 q : *shape) {
                const glm::vec3 p = q.x * ex + q.y * ey + glm::vec3(5, -2, 1);
                text += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " +
                        std::to_string(p.z) + "\n";
            }
            text += "f";
            const int n = int(shape->size());
            for (int i = 0; i < n; ++i) {
                text += ' ';
                text += std::to_string(reversed ? n - i : i + 1);
            }
            const TriangleMesh m = Parse(text + "\n");
            ASSERT_EQ(m.triangles.size(), shape->size() - 2);
            // The polygon's own orientation (the arrow runs clockwise in its 2D frame).
            const glm::dvec3 polygonNormal =
                glm::cross(glm::dvec3(ex), glm::dvec3(ey)) *
                ((reversed ? -1.0 : 1.0) * (shoelace > 0.0 ? 1.0 : -1.0));
            double area = 0.0;
            for (glm::uvec3 t : m.triangles) {
                glm::dvec3 normal;
                area += TriangleArea(m.positions, t, &normal);
                EXPECT_GT(glm::dot(normal, polygonNormal), 0.0)
                    << "a triangle flipped: it lies outside";
            }
            EXPECT_NEAR(area, std::abs(shoelace), 1e-4);
        }
    }
}

TEST(ObjLoader, NegativeIndicesCountBackFromTheLastVertex) {
    const TriangleMesh m =
        Parse("v 9 9 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf -5 -4 -1\n");
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.triangles[0], glm::uvec3(1, 2, 3));
    EXPECT_EQ(m.triangles[1], glm::uvec3(0, 1, 4));
}

TEST(ObjLoader, EveryCornerFormIsRead) {
    const std::string header =
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 2\nvn 0 0 1\n";
    const TriangleMesh m =
        Parse(header + "f 1 2 3\nf 1/1 2/2 3/3\nf 1//1 2//2 3//1\nf 1/1/2 2/2/2 3/3/1\n");
    ASSERT_EQ(m.triangles.size(), 4u);
    ASSERT_TRUE(m.HasNormals());
    EXPECT_FALSE(m.TriangleHasNormals(0));
    EXPECT_FALSE(m.TriangleHasNormals(1));
    EXPECT_EQ(m.triangleNormals[2], glm::ivec3(0, 1, 0));
    EXPECT_EQ(m.triangleNormals[3], glm::ivec3(1, 1, 0));
    EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));  // normalised
    // Negative vt and vn indices too.
    const TriangleMesh neg = Parse(header + "f -3/-3/-2 -2/-2/-2 -1/-1/-1\n");
    EXPECT_EQ(neg.triangleNormals[0], glm::ivec3(0, 0, 1));
}

TEST(ObjLoader, FacesWithSomeNormalsMissingUseTheGeometricNormal) {
    const TriangleMesh m =
        Parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2 3//1\nf 1//1 2//1 3//1\n");
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_FALSE(m.TriangleHasNormals(0));
    EXPECT_TRUE(m.TriangleHasNormals(1));
}

TEST(ObjLoader, LineEndingsBomCommentsAndContinuationsAreTolerated) {
    const TriangleMesh base = Parse(kTriangle);
    for (const std::string& text : {
             std::string("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n"),
             std::string("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3"),
             std::string("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3"),
             std::string("# exported by hand\n\n  v 0 0 0 # origin\nv\t1 0 0\nv 0 1 0 1.0\n#f 3 2 "
                         "1\nf 1 \\\n 2 3\n"),
             std::string(
                 "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3   "),  // vertex colours
         }) {
        std::vector<std::string> warnings;
        const TriangleMesh m = Parse(text, &warnings);
        EXPECT_EQ(m.positions, base.positions) << text;
        EXPECT_EQ(m.triangles, base.triangles) << text;
        EXPECT_TRUE(warnings.empty()) << text << warnings.front();
    }
}

TEST(ObjLoader, GroupAndMaterialStatementsAreIgnoredQuietly) {
    std::vector<std::string> warnings;
    const TriangleMesh m = Parse("mtllib scene.mtl\no Thing\ng body left\ns 1\nusemtl red\n" +
                                     std::string(kTriangle) + "s off\n",
                                 &warnings);
    EXPECT_EQ(m.triangles.size(), 1u);
    EXPECT_TRUE(warnings.empty());
}

TEST(ObjLoader, LinesAndPointsGetOneWarningAtTheFirst) {
    std::vector<std::string> warnings;
    const TriangleMesh m = Parse(std::string(kTriangle) + "l 1 2\np 3\nl 2 3 1\n", &warnings);
    EXPECT_EQ(m.triangles.size(), 1u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].rfind("m.obj:5:1: warning: 3 line or point elements ignored", 0), 0u)
        << warnings[0];
}

TEST(ObjLoader, FreeFormStatementsGetOneWarningEach) {
    std::vector<std::string> warnings;
    Parse(std::string(kTriangle) + "vp 0.5\nvp 0.2\ncstype bezier\n", &warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0],
              "m.obj:5:1: warning: unsupported OBJ statement 'vp' ignored (2 occurrences)");
    EXPECT_NE(warnings[1].find("m.obj:7:1: warning: unsupported OBJ statement 'cstype'"),
              std::string::npos);
}

TEST(ObjLoader, DegenerateTrianglesAreDroppedAndCountedInOneWarning) {
    std::vector<std::string> warnings;
    const TriangleMesh m =
        Parse(std::string(kTriangle) + "v 2 0 0\nf 1 1 2\nf 1 2 4\nf 3 2 1\n", &warnings);
    EXPECT_EQ(m.triangles.size(), 2u);  // the repeated index and the collinear one go
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(
        warnings[0].rfind("m.obj:6:3: warning: 2 degenerate triangles (zero area) dropped", 0), 0u)
        << warnings[0];
    EXPECT_NE(ErrorOf("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")
                  .find("m.obj:4:3: error: every triangle of the OBJ file is degenerate"),
              std::string::npos);
}

TEST(ObjLoader, EmptyMeshesAreErrors) {
    for (const char* text :
         {"", "# nothing\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "v 0 0 0\nl 1 1\n"}) {
        EXPECT_EQ(ErrorOf(text).rfind("m.obj:1:1: error: the OBJ file has no faces", 0), 0u)
            << text;
    }
}

TEST(ObjLoader, Utf16AndBinaryFilesAreClearErrors) {
    const std::string bom16("\xFF\xFEv\0 \0001\0", 9);
    EXPECT_EQ(ErrorOf(bom16).rfind("m.obj:1:1: error: UTF-16 text (byte order mark)", 0), 0u);
    const std::string bare16(
        "v\0 \0"
        "1\0",
        6);
    EXPECT_NE(ErrorOf(bare16).find("error: UTF-16 text (NUL bytes)"), std::string::npos);
    const std::string binary = std::string(kTriangle) + std::string(
                                                            "\x7f"
                                                            "ELF\x02\x01",
                                                            6);
    EXPECT_EQ(ErrorOf(binary), "m.obj:5:5: error: not a text OBJ file (control byte 0x02)");
}

TEST(ObjLoader, MalformedValuesAreErrorsAtTheirColumn) {
    EXPECT_EQ(ErrorOf("v 0 1.5.5 0\n"), "m.obj:1:5: error: malformed number '1.5.5' in vertex");
    EXPECT_EQ(ErrorOf("v 0 nan 0\n"), "m.obj:1:5: error: malformed number 'nan' in vertex");
    EXPECT_EQ(ErrorOf("v 0 1\n"), "m.obj:1:1: error: a vertex needs 3 values, found 2");
    EXPECT_EQ(ErrorOf("vn 0 0 1 1\n"),
              "m.obj:1:10: error: unexpected value '1' after the normal (at most 3)");
    EXPECT_EQ(ErrorOf("v 0 0 0\nv 1 0 0\nf 1 2\n"),
              "m.obj:3:1: error: a face needs at least 3 vertices, found 2");
    EXPECT_EQ(ErrorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"),
              "m.obj:4:7: error: vertex index 0 in '0' (OBJ indices start at 1)");
    EXPECT_EQ(
        ErrorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
        "m.obj:4:7: error: vertex index 4 in '4' is out of range (3 vertices defined so far)");
    EXPECT_EQ(
        ErrorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 -4 3\n"),
        "m.obj:4:5: error: vertex index -4 in '-4' is out of range (3 vertices defined so far)");
    EXPECT_EQ(
        ErrorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n"),
        "m.obj:4:3: error: normal index 1 in '1//1' is out of range (0 normals defined so far)");
    EXPECT_NE(ErrorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1/ 2 3\n")
                  .find("m.obj:4:3: error: malformed face corner"),
              std::string::npos);
    EXPECT_NE(ErrorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n")
                  .find("m.obj:4:5: error: malformed face corner 'x'"),
              std::string::npos);
}

TEST(ObjLoader, StrictModeTurnsWarningsIntoErrors) {
    try {
        Parse(std::string(kTriangle) + "p 1\n", nullptr, true);
        FAIL() << "strict mode accepted a point element";
    } catch (const SceneError& e) {
        EXPECT_EQ(
            std::string(e.what()).rfind("m.obj:5:1: error: 1 line or point element ignored", 0), 0u)
            << e.what();
    }
}

TEST(ObjLoader, MissingFileIsAnError) {
    try {
        LoadObj("/nonexistent/aperture/x.obj", nullptr);
        FAIL();
    } catch (const SceneError& e) {
        EXPECT_EQ(
            std::string(e.what()).rfind("/nonexistent/aperture/x.obj:1:1: error: cannot open", 0),
            0u);
    }
}

}  // namespace
}  // namespace aperture
