// The JSON edition of the scene format (2024 on: scenes/cornell.json of the course's base
// code), read onto the same scene model as the text editions (docs/scene-editions.md has the
// mapping and the base code's evidence for each key).
#pragma once

#include <string>
#include <string_view>

#include "tracer/scene/parser.h"

namespace aperture {

/// Parses a JSON scene; errors throw SceneError with FILE:LINE:COL, warnings go to
/// Scene::warnings (errors in strict mode), notes to Scene::notes.
Scene ReadJsonScene(std::string_view text, const std::string& fileName, const std::string& baseDir,
                    const ParseOptions& options);

}  // namespace aperture
