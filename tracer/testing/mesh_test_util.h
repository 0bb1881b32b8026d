// Helpers for the mesh tests: a scratch folder for OBJ files and scenes that reference them.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

#include "tracer/scene/parser.h"
#include "tracer/testing/mesh_generator.h"

namespace aperture::testing {

/// A folder for this test process, removed at exit.
inline const std::filesystem::path& MeshTestDir() {
    struct Dir {
        std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("aperture-mesh-tests-" + std::to_string(long(::getpid())));
        Dir() { std::filesystem::create_directories(path); }
        ~Dir() {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    };
    static Dir dir;
    return dir.path;
}

/// Writes `text` to MeshTestDir()/name and returns name.
inline std::string WriteTestFile(const std::string& name, const std::string& text) {
    FILE* f = std::fopen((MeshTestDir() / name).c_str(), "wb");
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
    return name;
}

/// The format's cube [-0.5, 0.5]^3 as an OBJ of six quads, wound outwards.
inline std::string WriteCubeObj(const std::string& name) {
    return WriteTestFile(name,
                         "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
                         "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
                         "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n");
}

inline std::string WriteBumpySphereObj(const std::string& name, const BumpySphereOptions& options) {
    WriteObj(MakeBumpySphere(options), (MeshTestDir() / name).string());
    return name;
}

/// Parses scene text whose OBJ paths are relative to MeshTestDir().
inline Scene ParseMeshScene(const std::string& text) {
    return ParseSceneText(text, "test.txt", MeshTestDir().string());
}

}  // namespace aperture::testing
