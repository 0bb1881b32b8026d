// Parser for the 2014 CIS 565 scene format (MATERIAL, CAMERA and OBJECT blocks). It accepts
// what the format's real users wrote (comments anywhere, blank lines, any key order, CRLF)
// and rejects, with FILE:LINE:COL, what the base code read silently as garbage: malformed
// numbers, missing or duplicate keys, dangling ids, missing OBJ files, out-of-range values.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "tracer/scene/scene.h"

namespace aperture {

struct ParseOptions {
    bool strict = false;  // strict: warnings become errors
};

/// what() is "FILE:LINE:COL: error: message" (1-based line and column of the offending token).
class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Reads and parses the scene file at `path`; OBJ paths resolve against its folder.
Scene LoadScene(const std::string& path, const ParseOptions& options = {});

/// Parses scene text; `fileName` names it in diagnostics, `baseDir` resolves OBJ paths.
Scene ParseSceneText(std::string_view text, const std::string& fileName, const std::string& baseDir,
                     const ParseOptions& options = {});

}  // namespace aperture
