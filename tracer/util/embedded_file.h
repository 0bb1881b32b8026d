// One text file compiled into the binary (cmake/EmbedText.cmake writes tables of them), so
// kernels can be compiled again at run time without any shader file beside the binary.
#pragma once

namespace aperture {

struct EmbeddedFile {
    const char* path;  // as an #include names it
    const char* text;
};

}  // namespace aperture
