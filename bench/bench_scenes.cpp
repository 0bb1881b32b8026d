#include "bench/bench_scenes.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "tracer/scene/parser.h"
#include "tracer/testing/mesh_generator.h"

namespace aperture::bench {

namespace {

std::filesystem::path GeneratedDir() {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "aperture-bench-meshes";
    std::filesystem::create_directories(dir);
    return dir;
}

// Writes `name` in the generated folder once (the same name gives the same content), under
// another name first, so that a concurrent run never reads half a file.
std::string WriteOnce(const std::string& name,
                      const std::function<void(const std::string& path)>& write) {
    const std::string file = (GeneratedDir() / name).string();
    if (!std::filesystem::exists(file)) {
        const std::string partial = file + "." + std::to_string(long(getpid()));
        write(partial);
        std::filesystem::rename(partial, file);
    }
    return file;
}

std::string SampleSceneText() {
    std::ifstream in(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

int EnvInt(const char* name, int fallback) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : fallback;
}

BenchScene SampleClosedFile() {
    return {"sample_closed", APERTURE_SOURCE_DIR "/scenes/sampleScene.txt"};
}
BenchScene SampleOpenFile() {
    return {"sample_open", APERTURE_SOURCE_DIR "/bench/scenes/sample_open.txt"};
}
BenchScene MaterialsFile() {
    return {"materials", APERTURE_SOURCE_DIR "/scenes/materials.txt"};
}
BenchScene MeshSceneFile() {
    return {"mesh_scene", APERTURE_SOURCE_DIR "/scenes/meshes/meshScene.txt"};
}
BenchScene HeavyShadingFile() {
    return {"heavy_shading", APERTURE_SOURCE_DIR "/bench/scenes/heavy_shading.txt"};
}

BenchScene MeshFile(int64_t triangles) {
    const std::string obj =
        WriteOnce("bumpy_" + std::to_string(triangles) + ".obj", [&](const std::string& path) {
            BumpySphereOptions m = BumpySphereWithTriangles(triangles);
            m.bump = 0.15f;
            m.normals = true;
            WriteObj(MakeBumpySphere(m), path);
        });
    const std::string name = "mesh" + std::to_string(triangles / 1000) + "k";
    const std::string scene = WriteOnce(name + ".txt", [&](const std::string& path) {
        std::ofstream(path) << SampleSceneText() << "\n\nOBJECT 9\n"
                            << obj
                            << "\nmaterial 0\nframe 0\nTRANS 1.5 2 3\nROTAT 0 30 0\nSCALE 3 3 3\n";
    });
    return {name, scene};
}

BenchScene MaterialTableFile(int count) {
    const std::string name = "materials" + std::to_string(count);
    const std::string scene = WriteOnce(name + ".txt", [&](const std::string& path) {
        std::ofstream out(path);
        out << SampleSceneText() << "\n";
        for (int id = 9; id < count; ++id) {
            out << "\nMATERIAL " << id
                << "\nRGB 1 1 1\nSPECEX 0\nSPECRGB 1 1 1\nREFL 0\nREFR 0\nREFRIOR 0\n"
                   "SCATTER 0\nABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE 0\n";
        }
    });
    return {name, scene};
}

Scene SampleClosed() {
    return LoadScene(SampleClosedFile().path);
}

}  // namespace aperture::bench
