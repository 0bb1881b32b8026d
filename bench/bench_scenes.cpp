#include "bench/bench_scenes.h"

#include <cstdlib>

#include "tracer/scene/parser.h"

namespace aperture::bench {

int EnvInt(const char* name, int fallback) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : fallback;
}

Scene SampleClosed() { return LoadScene(APERTURE_SOURCE_DIR "/scenes/sampleScene.txt"); }

Scene SampleOpen() {
    Scene scene = SampleClosed();
    // OBJECTs 0-4 are the floor, back wall, ceiling and side walls.
    scene.objects.erase(scene.objects.begin(), scene.objects.begin() + 5);
    return scene;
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
