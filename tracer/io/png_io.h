// 8-bit sRGB PNG previews of the linear radiance.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tracer/io/image.h"

namespace aperture {

/// The exact sRGB transfer curve (IEC 61966-2-1) of `linear` clamped to [0, 1], scaled to
/// 0..255 and rounded to nearest; NaN and +-inf give 0 so one bad pixel cannot print white.
uint8_t LinearToSrgb8(float linear);

/// Writes `linear` as an 8-bit sRGB RGB PNG (tagged sRGB), through WriteFileAtomically.
void WritePng(const std::string& path, const ImageRGB& linear);

/// Reads any PNG as 8-bit RGB, interleaved, row 0 at the top; sets *width and *height.
std::vector<uint8_t> ReadPngRgb8(const std::string& path, int* width, int* height);

}  // namespace aperture
