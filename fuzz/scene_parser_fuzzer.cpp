// libFuzzer target: the scene readers of every edition, tolerant and --strict, on arbitrary
// bytes: each input is read once as a text scene (edition detected from its content) and
// once under a .json name (the JSON reader).
// The contract under test: any input either parses or throws SceneError whose text starts
// with the file name and a position; nothing else may escape, crash, leak or hang. OBJ paths
// resolve against the tree's scenes/ folder so the seeds' meshes load too.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "tracer/scene/parser.h"

namespace {

void ParseOnce(std::string_view text, bool strict, const std::string& fileName) {
    try {
        aperture::ParseSceneText(text, fileName, APERTURE_FUZZ_SCENE_DIR,
                                 aperture::ParseOptions{.strict = strict});
    } catch (const aperture::SceneError& e) {
        // Every error names a position; an error without one is a bug worth stopping for.
        // OBJ errors name the OBJ file instead of fuzz.txt, so only the shape is checked.
        const std::string_view what = e.what();
        if (what.find(": error: ") == std::string_view::npos)
            std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    for (const char* name : {"fuzz.txt", "fuzz.json"}) {
        ParseOnce(text, /*strict=*/false, name);
        ParseOnce(text, /*strict=*/true, name);
    }
    return 0;
}
