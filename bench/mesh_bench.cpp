// Mesh scale benchmark (a plain timing executable): for procedural bumpy spheres of about
// 1k, 10k, 100k and 1M triangles placed in the sample scene, reports OBJ load and BVH build
// seconds, the scene's GPU memory, and rays/s relative to the sample scene alone.
//   aperture_mesh_bench [--sizes 1000,10000] [--res 200] [--spp 8] [--device N] [--out FILE.jsonl]
//                       [--sample scenes/sampleScene.txt]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tracer/renderers/megakernel/megakernel_renderer.h"
#include "tracer/scene/parser.h"
#include "tracer/testing/mesh_generator.h"

namespace aperture {
namespace {

struct Options {
    std::vector<int64_t> sizes = {1000, 10000, 100000, 1000000};
    int res = 200;
    int64_t spp = 8;
    std::string device;
    std::string out;
    std::string sample = APERTURE_SOURCE_DIR "/scenes/sampleScene.txt";
};

struct Measure {
    double raysPerSecond = 0.0;
    double seconds = 0.0;
    uint64_t rays = 0;
};

Measure RenderOnce(vk::Context& ctx, const Scene& scene, const GpuSceneData& data,
                   const Options& o) {
    MegakernelRenderer tracer(ctx, data);
    const RenderSettings s{.width = o.res, .height = o.res, .spp = o.spp, .seed = 1, .maxDepth = 8};
    const CameraBasis camera = ComputeCameraBasis(scene.camera, 0, o.res, o.res);
    // One warm-up batch (pipeline compilation, caches), then the measured render.
    tracer.Render({.width = o.res, .height = o.res, .spp = 1, .maxDepth = 8}, camera, {}, nullptr,
                  nullptr);
    RenderStats stats;
    tracer.Render(s, camera, {}, nullptr, &stats);
    return {double(stats.rays) / stats.seconds, stats.seconds, stats.rays};
}

std::string ReadFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

int Run(const Options& o) {
    auto ctx = vk::Context::Create({.device = o.device});
    std::printf("device: %s\n", ctx->Info().Describe().c_str());
    const std::string& samplePath = o.sample;
    const Scene sample = LoadScene(samplePath);
    const Measure base = RenderOnce(*ctx, sample, BuildGpuScene(sample, 0), o);
    std::printf("sample scene: %.3g rays/s (%dx%d, %lld spp, depth 8)\n", base.raysPerSecond, o.res,
                o.res, (long long)o.spp);
    std::printf("%10s %10s %9s %9s %10s %12s %9s\n", "triangles", "OBJ MB", "load s", "build s",
                "GPU MB", "rays/s", "relative");
    FILE* out = o.out.empty() ? nullptr : std::fopen(o.out.c_str(), "a");

    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("aperture-mesh-bench-" + std::to_string(long(getpid())));
    std::filesystem::create_directories(dir);
    const std::string sampleText = ReadFile(samplePath);
    for (int64_t size : o.sizes) {
        BumpySphereOptions m = BumpySphereWithTriangles(size);
        m.bump = 0.15f;
        m.normals = true;
        const std::string obj = (dir / ("bumpy_" + std::to_string(size) + ".obj")).string();
        WriteObj(MakeBumpySphere(m), obj);
        // The sample scene with the mesh as OBJECT 9, in front of its spheres (white diffuse).
        const std::string text =
            sampleText + "\n\nOBJECT 9\n" + obj +
            "\nmaterial 0\nframe 0\nTRANS 1.5 2 3\nROTAT 0 30 0\nSCALE 3 3 3\n";
        const Scene scene = ParseSceneText(text, "mesh_bench.txt", dir.string());
        const auto meshes = LoadSceneMeshes(scene);
        const GpuSceneData data = BuildGpuScene(scene, 0, meshes);
        const Measure r = RenderOnce(*ctx, scene, data, o);
        const double objMb = double(std::filesystem::file_size(obj)) / 1e6;
        const double gpuMb = double(data.Bytes()) / 1e6;
        std::printf("%10zu %10.1f %9.3f %9.3f %10.2f %12.3g %9.3f\n", meshes->triangles.size(),
                    objMb, meshes->loadSeconds, meshes->buildSeconds, gpuMb, r.raysPerSecond,
                    r.raysPerSecond / base.raysPerSecond);
        std::fflush(stdout);
        if (out) {
            std::fprintf(
                out,
                "{\"device\": \"%s\", \"triangles\": %zu, \"obj_mb\": %.2f, \"load_s\": %.4f, "
                "\"build_s\": %.4f, \"bvh_depth\": %d, \"gpu_mb\": %.3f, \"rays_per_s\": %.5g, "
                "\"sample_rays_per_s\": %.5g, \"relative\": %.4f, \"res\": %d, \"spp\": %lld}\n",
                ctx->Info().name.c_str(), meshes->triangles.size(), objMb, meshes->loadSeconds,
                meshes->buildSeconds, meshes->meshes[0].bvhDepth, gpuMb, r.raysPerSecond,
                base.raysPerSecond, r.raysPerSecond / base.raysPerSecond, o.res, (long long)o.spp);
        }
        std::filesystem::remove(obj);
    }
    if (out)
        std::fclose(out);
    std::filesystem::remove_all(dir);
    return 0;
}

}  // namespace
}  // namespace aperture

int main(int argc, char** argv) {
    aperture::Options o;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i], value = argv[i + 1];
        if (flag == "--sizes") {
            o.sizes.clear();
            std::stringstream s(value);
            for (std::string item; std::getline(s, item, ',');)
                o.sizes.push_back(std::stoll(item));
        } else if (flag == "--res") {
            o.res = std::stoi(value);
        } else if (flag == "--spp") {
            o.spp = std::stoll(value);
        } else if (flag == "--device") {
            o.device = value;
        } else if (flag == "--sample") {
            o.sample = value;
        } else if (flag == "--out") {
            o.out = value;
        } else {
            std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
            return 2;
        }
    }
    try {
        return aperture::Run(o);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aperture_mesh_bench: error: %s\n", e.what());
        return 1;
    }
}
