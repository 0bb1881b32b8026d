// Parser for every edition of the CIS 565 scene format (docs/scene-editions.md): the text
// editions' MATERIAL, CAMERA and OBJECT blocks and the JSON edition. It accepts what the
// format's real users wrote (comments anywhere, blank lines, any key order, CRLF). What the
// format does not allow but real files have (REFR 1.5, trailing commas, `material -1`) is
// repaired with one warning in the default tolerant mode, and is an error naming
// FILE:LINE:COL in strict mode; what cannot be read faithfully (missing files, numbers with
// no single meaning) is an error in both.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "tracer/scene/edition.h"
#include "tracer/scene/scene.h"

namespace aperture {

struct ParseOptions {
    bool strict = false;             // strict: warnings become errors, nothing is repaired
    std::optional<Edition> edition;  // --edition: read as this edition; default: detected
};

/// what() is "FILE:LINE:COL: error: message" (1-based line and column of the offending token).
class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Reads and parses the scene file at `path`; OBJ paths resolve against its folder.
Scene LoadScene(const std::string& path, const ParseOptions& options = {});

/// Parses scene text of any edition (DetectEdition, or options.edition); `fileName` names it in
/// diagnostics (and a `.json` name means JSON), `baseDir` resolves mesh paths.
Scene ParseSceneText(std::string_view text, const std::string& fileName, const std::string& baseDir,
                     const ParseOptions& options = {});

}  // namespace aperture
