// What render, view and convert do alike with their scene: load it (--strict, --edition) and
// report its notes and warnings; take its DEPTH (2015 on) as the max depth where --max-depth
// is not given, as its ITERATIONS is the default spp (DEPTH counts the bounces of a path, which
// is what --max-depth counts: docs/scene-editions.md).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "shaders/shared/gpu_types.h"
#include "tracer/scene/parser.h"
#include "tracer/scene/scene.h"
#include "tracer/util/log.h"

namespace aperture {

/// The scene at `path`, its notes logged (Info) and its warnings on stderr. Throws SceneError.
inline Scene LoadSceneReporting(const std::string& path, bool strict, const std::string& edition) {
    Scene scene =
        LoadScene(path, ParseOptions{.strict = strict, .edition = ParseEditionName(edition)});
    for (const std::string& note : scene.notes)
        Info(note);
    for (const std::string& w : scene.warnings)
        std::fprintf(stderr, "%s\n", w.c_str());
    return scene;
}

struct SceneDepth {
    uint32_t depth;    // DEPTH, clamped to the shaders' limit
    std::string note;  // what the command says it did
};

/// The depth a command takes from the scene without --max-depth; nullopt without DEPTH.
inline std::optional<SceneDepth> SceneDepthDefault(const Scene& scene) {
    if (scene.camera.maxDepth <= 0)
        return std::nullopt;
    const uint32_t depth = std::min<uint32_t>(uint32_t(scene.camera.maxDepth), gpu::kMaxDepthLimit);
    return SceneDepth{.depth = depth,
                      .note = "max depth " + std::to_string(depth) + " from the scene's DEPTH " +
                              std::to_string(scene.camera.maxDepth) +
                              " (--max-depth overrides it)"};
}

}  // namespace aperture
