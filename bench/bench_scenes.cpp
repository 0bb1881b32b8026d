#include "bench/bench_scenes.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tracer/scene/mesh_generator.h"
#include "tracer/scene/parser.h"

namespace aperture::bench {

int EnvInt(const char* name, int fallback) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : fallback;
}

Scene SampleClosed() {
    return LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
}

Scene SampleOpen() {
    Scene scene = SampleClosed();
    // OBJECTs 0-4 are the floor, back wall, ceiling and side walls.
    scene.objects.erase(scene.objects.begin(), scene.objects.begin() + 5);
    return scene;
}

Scene SampleWithMesh(int64_t triangles) {
    // Kept between runs (the same size gives the same file); written under another name
    // first, so that a concurrent run never reads half a file.
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "aperture-bench-meshes";
    std::filesystem::create_directories(dir);
    const std::string obj = (dir / ("bumpy_" + std::to_string(triangles) + ".obj")).string();
    if (!std::filesystem::exists(obj)) {
        BumpySphereOptions m = BumpySphereWithTriangles(triangles);
        m.bump = 0.15f;
        m.normals = true;
        const std::string partial = obj + "." + std::to_string(long(getpid()));
        WriteObj(MakeBumpySphere(m), partial);
        std::filesystem::rename(partial, obj);
    }
    std::ifstream in(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt");
    std::ostringstream text;
    text << in.rdbuf() << "\n\nOBJECT 9\n"
         << obj << "\nmaterial 0\nframe 0\nTRANS 1.5 2 3\nROTAT 0 30 0\nSCALE 3 3 3\n";
    return ParseSceneText(text.str(), "bench_mesh.txt", dir.string());
}

Scene SampleWithMaterials(int count) {
    Scene scene = SampleClosed();
    const size_t base = scene.materials.size();
    for (int i = int(base); i < count; ++i) {
        // Copies of the white wall's material; the objects keep theirs, so the image is the
        // same and only the table (what each hit indexes) grows.
        scene.materials.push_back(scene.materials[0]);
    }
    return scene;
}

}  // namespace aperture::bench
