// Naming rules for render outputs: per-frame names and the image format a name implies.
#pragma once

#include <string>

namespace aperture {

/// Inserts ".<frame>" before the extension of the file name: "test.exr" -> "test.0.exr",
/// "a/b.c/x.exr" -> "a/b.c/x.3.exr". Dots in folder names are not extensions
/// ("out.d/img" -> "out.d/img.3") and neither is a leading dot (".hidden" -> ".hidden.3").
/// Throws when the path names no file (empty, or ends in '/') or frame is negative.
std::string InsertFrameNumber(const std::string& path, int frame);

/// Replaces the file name's extension (same rules as above) by `ext`, which is empty or
/// starts with '.': ("a/x.exr", ".png") -> "a/x.png", ("a/x", ".png") -> "a/x.png".
std::string ReplaceExtension(const std::string& path, const std::string& ext);

/// The file name's extension including the dot ("" when it has none).
std::string FileExtension(const std::string& path);

enum class ImageFormat { Exr, Png };

/// By extension, case-insensitive (".exr", ".EXR", ".png"); anything else throws a
/// std::runtime_error naming the path and the supported extensions.
ImageFormat FormatFromPath(const std::string& path);

}  // namespace aperture
