#include "tracer/io/output_paths.h"

#include <stdexcept>
#include <string_view>

namespace aperture {

namespace {

struct SplitName {
    size_t nameStart;  // first character of the file name
    size_t extStart;   // the extension's dot, or path.size() when there is none
};

SplitName Split(const std::string& path, const char* caller) {
    const size_t slash = path.rfind('/');
    const size_t nameStart = slash == std::string::npos ? 0 : slash + 1;
    if (nameStart == path.size())
        throw std::runtime_error(std::string(caller) + ": \"" + path + "\" names no file");
    const std::string_view name = std::string_view(path).substr(nameStart);
    // "." and ".." are folders; a leading dot makes a hidden name, not an extension.
    if (name == "." || name == "..")
        throw std::runtime_error(std::string(caller) + ": \"" + path + "\" names a folder");
    const size_t dot = name.rfind('.');
    if (dot == std::string_view::npos || dot == 0)
        return {nameStart, path.size()};
    return {nameStart, nameStart + dot};
}

}  // namespace

std::string InsertFrameNumber(const std::string& path, int frame) {
    if (frame < 0)
        throw std::runtime_error("InsertFrameNumber: negative frame " + std::to_string(frame) +
                                 " for \"" + path + "\"");
    const SplitName s = Split(path, "InsertFrameNumber");
    return path.substr(0, s.extStart) + "." + std::to_string(frame) + path.substr(s.extStart);
}

std::string ReplaceExtension(const std::string& path, const std::string& ext) {
    if (!ext.empty() && (ext[0] != '.' || ext.size() == 1 || ext.find('/') != std::string::npos))
        throw std::runtime_error("ReplaceExtension: \"" + ext +
                                 "\" is not an extension like \".exr\"");
    const SplitName s = Split(path, "ReplaceExtension");
    return path.substr(0, s.extStart) + ext;
}

std::string FileExtension(const std::string& path) {
    const SplitName s = Split(path, "FileExtension");
    return path.substr(s.extStart);
}

ImageFormat FormatFromPath(const std::string& path) {
    std::string ext;
    try {
        ext = FileExtension(path);
    } catch (const std::runtime_error&) {
        // Report it as an unsupported name below, with the list of what works.
    }
    for (char& c : ext)
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
    if (ext == ".exr")
        return ImageFormat::Exr;
    if (ext == ".png")
        return ImageFormat::Png;
    throw std::runtime_error(path + ": unsupported image extension \"" + ext +
                             "\" (supported: .exr, .png)");
}

}  // namespace aperture
