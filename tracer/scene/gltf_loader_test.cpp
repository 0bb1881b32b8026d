// glTF 2.0 meshes through tinygltf: the same triangles from a .gltf (buffer as a data URI) and
// a .glb, placed by the node transform, and the same BVH as an OBJ of those triangles.
#include "tracer/scene/gltf_loader.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "tracer/scene/bvh.h"
#include "tracer/scene/parser.h"

namespace aperture {
namespace {

namespace fs = std::filesystem;

// One triangle (0,0,0) (1,0,0) (0,1,0), indices 0 1 2 as uint16, padded to 44 bytes.
std::string TriangleBuffer() {
    const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint16_t i[4] = {0, 1, 2, 0};
    std::string bytes(44, '\0');
    std::memcpy(bytes.data(), p, 36);
    std::memcpy(bytes.data() + 36, i, 8);
    return bytes;
}

std::string Base64(const std::string& in) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t k = 0; k < in.size(); k += 3) {
        uint32_t v = uint32_t(uint8_t(in[k])) << 16;
        if (k + 1 < in.size())
            v |= uint32_t(uint8_t(in[k + 1])) << 8;
        if (k + 2 < in.size())
            v |= uint32_t(uint8_t(in[k + 2]));
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += k + 1 < in.size() ? table[(v >> 6) & 63] : '=';
        out += k + 2 < in.size() ? table[v & 63] : '=';
    }
    return out;
}

std::string GltfJson(const std::string& bufferUri, const std::string& node) {
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [)" +
           node + R"(],
  "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{)" +
           bufferUri + R"("byteLength": 44}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]})";
}

void PutU32(std::string& s, uint32_t v) {
    s.append(reinterpret_cast<const char*>(&v), 4);
}

class GltfFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / "aperture_gltf_test";
        fs::create_directories(dir_);
        const std::string node = R"({"mesh": 0, "translation": [1, 2, 3]})";
        std::ofstream(dir_ / "tri.gltf") << GltfJson(
            "\"uri\": \"data:application/octet-stream;base64," + Base64(TriangleBuffer()) + "\", ",
            node);
        std::ofstream(dir_ / "mirrored.gltf") << GltfJson(
            "\"uri\": \"data:application/octet-stream;base64," + Base64(TriangleBuffer()) + "\", ",
            R"({"mesh": 0, "scale": [-1, 1, 1]})");
        std::string json = GltfJson("", node);
        while (json.size() % 4)
            json += ' ';
        const std::string bin = TriangleBuffer();
        std::string glb = "glTF";
        PutU32(glb, 2);
        PutU32(glb, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
        PutU32(glb, uint32_t(json.size()));
        PutU32(glb, 0x4E4F534A);  // JSON
        glb += json;
        PutU32(glb, uint32_t(bin.size()));
        PutU32(glb, 0x004E4942);  // BIN
        glb += bin;
        std::ofstream(dir_ / "tri.glb", std::ios::binary) << glb;
        std::ofstream(dir_ / "broken.gltf") << "{ not json";
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(GltfFiles, TextAndBinaryGiveTheSameTrianglesPlacedByTheirNode) {
    for (const char* name : {"tri.gltf", "tri.glb"}) {
        std::vector<std::string> warnings;
        const TriangleMesh mesh = LoadMeshFile((dir_ / name).string(), &warnings);
        EXPECT_TRUE(warnings.empty()) << name;
        ASSERT_EQ(mesh.triangles.size(), 1u) << name;
        ASSERT_EQ(mesh.positions.size(), 3u);
        EXPECT_EQ(mesh.positions[0], glm::vec3(1, 2, 3));
        EXPECT_EQ(mesh.positions[1], glm::vec3(2, 2, 3));
        EXPECT_EQ(mesh.positions[2], glm::vec3(1, 3, 3));
        EXPECT_EQ(mesh.triangles[0], glm::uvec3(0, 1, 2));
        EXPECT_FALSE(mesh.HasNormals());
    }
}

TEST_F(GltfFiles, AMirroringNodeKeepsTheFrontFaceInFront) {
    const TriangleMesh mesh = LoadMeshFile((dir_ / "mirrored.gltf").string(), nullptr);
    ASSERT_EQ(mesh.triangles.size(), 1u);
    EXPECT_EQ(mesh.positions[1], glm::vec3(-1, 0, 0));
    const glm::uvec3 t = mesh.triangles[0];
    const glm::vec3 n = glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                   mesh.positions[t.z] - mesh.positions[t.x]);
    EXPECT_GT(n.z, 0.0f);  // the file's front (+z) stays the front
}

TEST_F(GltfFiles, TheSameBvhAsTheObjOfTheSameTriangles) {
    const TriangleMesh gltf = LoadMeshFile((dir_ / "tri.glb").string(), nullptr);
    const TriangleMesh obj = ParseObjText("v 1 2 3\nv 2 2 3\nv 1 3 3\nf 1 2 3\n", "t.obj", nullptr);
    const auto bounds = [](const TriangleMesh& m) {
        std::vector<Bounds3> b(m.triangles.size());
        for (size_t i = 0; i < m.triangles.size(); ++i)
            for (int k = 0; k < 3; ++k)
                b[i].Extend(m.positions[m.triangles[i][k]]);
        return b;
    };
    const Bvh a = BuildBvh(bounds(gltf));
    const Bvh b = BuildBvh(bounds(obj));
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    EXPECT_EQ(a.nodes[0].bounds.lo, b.nodes[0].bounds.lo);
    EXPECT_EQ(a.nodes[0].bounds.hi, b.nodes[0].bounds.hi);
}

TEST_F(GltfFiles, ErrorsNameTheFile) {
    try {
        LoadMeshFile((dir_ / "broken.gltf").string(), nullptr);
        ADD_FAILURE() << "a broken glTF loaded";
    } catch (const SceneError& e) {
        EXPECT_EQ(
            std::string(e.what()).rfind((dir_ / "broken.gltf").string() + ":1:1: error: "
                                                                          "cannot read glTF file",
                                        0),
            0u)
            << e.what();
    }
}

TEST_F(GltfFiles, SceneFilesNameGltfMeshesLikeObjOnes) {
    const std::string scene =
        "MATERIAL 0\nRGB 1 1 1\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\nEMITTANCE 0\n"
        "\nCAMERA\nRES 8 8\nFOVY 45\nITERATIONS 1\nDEPTH 2\nFILE x\nEYE 0 0 5\nVIEW 0 0 -1\n"
        "UP 0 1 0\n\nOBJECT 0\ntri.glb\nmaterial 0\nTRANS 0 0 0\nROTAT 0 0 0\nSCALE 1 1 1\n";
    const Scene s = ParseSceneText(scene, "t.txt", dir_.string());
    EXPECT_EQ(s.objects[0].type, ShapeType::Mesh);
    EXPECT_EQ(s.objects[0].meshPath, (dir_ / "tri.glb").generic_string());
}

}  // namespace
}  // namespace aperture
