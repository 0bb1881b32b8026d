#include "tracer/io/png_io.h"

#include <png.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "tracer/io/atomic_file.h"

namespace aperture {

uint8_t LinearToSrgb8(float linear) {
    if (!std::isfinite(linear))
        return 0;
    // Double precision keeps values that land near a half code (0.5 -> 187.516) on the
    // correct side of the rounding.
    const double v = std::fmin(std::fmax(static_cast<double>(linear), 0.0), 1.0);
    const double encoded = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
    return static_cast<uint8_t>(std::lround(std::fmin(std::fmax(encoded * 255.0, 0.0), 255.0)));
}

// libpng's simplified API is used on purpose: it reports errors through png_image.message
// instead of longjmp, which would skip C++ destructors.
void WritePng(const std::string& path, const ImageRGB& linear) {
    if (!linear.Consistent() || linear.width <= 0 || linear.height <= 0)
        throw std::runtime_error(path + ": cannot write PNG: image is " +
                                 std::to_string(linear.width) + "x" +
                                 std::to_string(linear.height) + " with " +
                                 std::to_string(linear.rgb.size()) + " floats");

    std::vector<uint8_t> bytes(linear.rgb.size());
    for (size_t i = 0; i < bytes.size(); ++i)
        bytes[i] = LinearToSrgb8(linear.rgb[i]);

    WriteFileAtomically(path, [&](const std::string& tmp) {
        png_image image;
        std::memset(&image, 0, sizeof(image));
        image.version = PNG_IMAGE_VERSION;
        image.width = static_cast<png_uint_32>(linear.width);
        image.height = static_cast<png_uint_32>(linear.height);
        image.format = PNG_FORMAT_RGB;  // 8-bit, non-linear: libpng writes an sRGB chunk
        const bool ok = png_image_write_to_file(&image, tmp.c_str(), /*convert_to_8bit=*/0,
                                                bytes.data(), /*row_stride=*/0,
                                                /*colormap=*/nullptr) != 0;
        const std::string message = image.message;
        png_image_free(&image);
        if (!ok)
            throw std::runtime_error(path + ": cannot write PNG: " + message);
    });
}

std::vector<uint8_t> ReadPngRgb8(const std::string& path, int* width, int* height) {
    png_image image;
    std::memset(&image, 0, sizeof(image));
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str())) {
        const std::string message = image.message;
        png_image_free(&image);
        throw std::runtime_error(path + ": cannot read PNG: " + message);
    }
    image.format = PNG_FORMAT_RGB;
    std::vector<uint8_t> bytes(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, /*background=*/nullptr, bytes.data(), /*row_stride=*/0,
                               /*colormap=*/nullptr)) {
        const std::string message = image.message;
        png_image_free(&image);
        throw std::runtime_error(path + ": cannot read PNG: " + message);
    }
    if (width)
        *width = static_cast<int>(image.width);
    if (height)
        *height = static_cast<int>(image.height);
    png_image_free(&image);
    return bytes;
}

}  // namespace aperture
