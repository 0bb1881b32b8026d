// Internal to the JSON scene reader (json_scene_reader.cpp, json_materials.cpp): the parsed
// document, where each value was written, and diagnostics at those places.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "tracer/scene/json_source_map.h"
#include "tracer/scene/scene.h"
#include "tracer/scene/tokenizer.h"

namespace aperture {

class JsonReadContext {
public:
    JsonReadContext(std::string fileName, bool strict, JsonSourceMap map)
        : diag(std::move(fileName), strict), map_(std::move(map)) {}

    /// Where the value at `pointer` starts; its nearest recorded ancestor if it has none.
    JsonPosition At(std::string_view pointer) const;
    SourceLoc Loc(std::string_view pointer) const {
        const JsonPosition p = At(pointer);
        return {diag.file(), p.line, p.column};
    }
    [[noreturn]] void Error(std::string_view pointer, std::string_view message) const {
        const JsonPosition p = At(pointer);
        diag.Error(p.line, p.column, message);
    }
    void Warn(std::string_view pointer, std::string_view message, WarningKind kind = {}) {
        const JsonPosition p = At(pointer);
        diag.Warn(p.line, p.column, message, std::move(kind));
    }
    void Tolerate(std::string_view pointer, std::string_view problem, std::string_view fix,
                  WarningKind kind = {}) {
        const JsonPosition p = At(pointer);
        diag.Tolerate(p.line, p.column, problem, fix, std::move(kind));
    }
    void Note(std::string_view pointer, std::string_view message) {
        const JsonPosition p = At(pointer);
        diag.Note(p.line, p.column, message);
    }

    /// A finite number that fits a float; an error naming `what` otherwise.
    double Number(const nlohmann::json& value, std::string_view pointer, std::string_view what);
    /// Three numbers `[x, y, z]`.
    glm::vec3 Vec3(const nlohmann::json& value, std::string_view pointer, std::string_view what);

    Diagnostics diag;

private:
    JsonSourceMap map_;
};

/// "RGB" in "/Materials/light": the quoted key path for messages, `Materials.light.RGB`.
std::string JsonPathText(std::string_view pointer);

/// One entry of "Materials": reads TYPE, RGB, EMITTANCE, ROUGHNESS and the students' common
/// types and keys onto Material.
Material ReadJsonMaterial(JsonReadContext& context, const nlohmann::json& value,
                          const std::string& pointer, const std::string& name);

}  // namespace aperture
