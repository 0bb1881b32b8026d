// libFuzzer target: the OBJ loader (tokens, faces, negative indices, n-gon ear clipping),
// tolerant and --strict. Any input either loads or throws SceneError with a position.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "tracer/scene/obj_loader.h"
#include "tracer/scene/parser.h"

namespace {

void LoadOnce(std::string_view text, bool strict) {
    std::vector<std::string> warnings;
    try {
        const aperture::TriangleMesh mesh = aperture::ParseObjText(
            text, "fuzz.obj", &warnings, aperture::ObjLoadOptions{.strict = strict});
        // What the renderer relies on: every index is in range.
        for (const auto& t : mesh.triangles)
            if (t.x >= mesh.positions.size() || t.y >= mesh.positions.size() ||
                t.z >= mesh.positions.size())
                std::abort();
        if (mesh.HasNormals() && mesh.triangleNormals.size() != mesh.triangles.size())
            std::abort();
        for (const auto& n : mesh.triangleNormals)
            if (n.x >= int(mesh.normals.size()) || n.y >= int(mesh.normals.size()) ||
                n.z >= int(mesh.normals.size()))
                std::abort();
    } catch (const aperture::SceneError& e) {
        if (std::string_view(e.what()).rfind("fuzz.obj:", 0) != 0)
            std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    LoadOnce(text, /*strict=*/false);
    LoadOnce(text, /*strict=*/true);
    return 0;
}
