// libFuzzer target: the POV-Ray and Mitsuba converters on whatever scene the tolerant parser
// accepts. A parsed scene is valid by the parser's contract, so a converter may refuse it only
// with std::runtime_error (documented: frames out of range, what cannot be converted).
#include <cstdint>
#include <string>
#include <string_view>

#include "converters/mitsuba.h"
#include "converters/povray.h"
#include "tracer/scene/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    aperture::Scene scene;
    try {
        scene = aperture::ParseSceneText(text, "fuzz.txt", APERTURE_FUZZ_SCENE_DIR);
    } catch (const aperture::SceneError&) {
        return 0;  // the parser fuzzer covers rejected inputs
    }
    // The resolution is capped so that a RES of 1e9 does not only measure string formatting.
    aperture::ConvertOptions options{.width = 64, .height = 48, .spp = 4};
    for (aperture::PovMode mode : {aperture::PovMode::Direct, aperture::PovMode::Gi}) {
        options.povMode = mode;
        try {
            (void)aperture::ToPovray(scene, options);
        } catch (const std::runtime_error&) {
        }
    }
    try {
        (void)aperture::ToMitsuba(scene, options);
    } catch (const std::runtime_error&) {
    }
    return 0;
}
