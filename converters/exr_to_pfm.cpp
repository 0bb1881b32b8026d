// aperture-exr2pfm IN.exr OUT.pfm [OUT_VARIANCE.pfm]: EXR (float or half, as POV-Ray writes
// it) to little-endian PFM, so the Python reference runner can read images with numpy alone
// (Debian's python3-openimageio drags ~260 libraries along; the tracer's reader is right here).
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

#include "tracer/io/exr_io.h"

namespace {

// PFM stores rows bottom-up; ImageRGB is top-down.
void WritePfm(const std::string& path, const aperture::ImageRGB& image) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
        throw std::runtime_error("cannot write " + path);
    std::fprintf(f, "PF\n%d %d\n-1.0\n", image.width, image.height);
    for (int y = image.height - 1; y >= 0; --y) {
        std::fwrite(image.Pixel(0, y), sizeof(float), size_t(image.width) * 3, f);
    }
    if (std::fclose(f) != 0)
        throw std::runtime_error("cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 && argc != 4) {
        std::fputs("usage: aperture-exr2pfm IN.exr OUT.pfm [OUT_VARIANCE.pfm]\n", stderr);
        return 2;
    }
    try {
        const aperture::ExrImage exr = aperture::ReadExr(argv[1]);
        WritePfm(argv[2], exr.radiance);
        if (argc == 4) {
            if (!exr.variance)
                throw std::runtime_error(std::string(argv[1]) + " has no variance layer");
            WritePfm(argv[3], *exr.variance);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aperture-exr2pfm: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
