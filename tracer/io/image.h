// In-memory image exchanged between the renderer and the image writers.
#pragma once

#include <cstddef>
#include <vector>

namespace aperture {

/// Interleaved linear RGB, float32, row 0 is the top of the image (the order the camera
/// and every file format here use, so no writer has to flip). Kept an aggregate so
/// `ImageRGB{w, h, std::move(data)}` works.
struct ImageRGB {
    int width = 0, height = 0;
    std::vector<float> rgb;  // width * height * 3

    float* Pixel(int x, int y) { return rgb.data() + Offset(x, y); }
    const float* Pixel(int x, int y) const { return rgb.data() + Offset(x, y); }

    /// True when rgb holds exactly width * height pixels; writers refuse anything else
    /// rather than read past the end.
    bool Consistent() const {
        return width >= 0 && height >= 0 &&
               rgb.size() == static_cast<size_t>(width) * static_cast<size_t>(height) * 3;
    }

private:
    size_t Offset(int x, int y) const {
        return (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3;
    }
};

/// A black width x height image.
inline ImageRGB MakeImageRGB(int width, int height) {
    ImageRGB image;
    image.width = width;
    image.height = height;
    image.rgb.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 3, 0.0f);
    return image;
}

}  // namespace aperture
