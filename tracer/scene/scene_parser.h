// Internal to the scene parser: the state shared by parser.cpp (driver, value readers, whole-
// scene checks) and parser_blocks.cpp (the MATERIAL, CAMERA and OBJECT blocks).
#pragma once

#include <array>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "tracer/scene/parser.h"
#include "tracer/scene/tokenizer.h"

namespace aperture {

class SceneParser {
public:
    SceneParser(std::string_view text, const std::string& fileName, const std::string& baseDir,
                const ParseOptions& options);
    Scene Parse();

private:
    // Where a key of a block or frame was first given: for duplicate errors and for checks that
    // can only run when the block ends (REFL + REFR, UP against VIEW).
    struct KeyUse {
        int line = 0;
        int keyColumn = 0;
        int valueColumn = 0;
    };
    using KeySet = std::map<std::string, KeyUse, std::less<>>;

    // What the whole-scene checks need to know about an object beyond Object itself.
    struct ObjectSource {
        KeyUse material;             // the `material <id>` line
        std::vector<KeyUse> frames;  // each `frame N` line
    };

    bool IsBlockHeader(size_t i) const;
    size_t BlockEnd(size_t begin) const;

    void ParseMaterial(size_t begin, size_t end);
    void ParseCamera(size_t begin, size_t end);
    void ParseObject(size_t begin, size_t end);
    void ParseObjectType(const Line& line, Object& object);
    void CheckScene();

    // Header `NAME <id>` whose id must be `expected` (ids count 0, 1, 2, ... in file order).
    int ReadHeaderId(const Line& header, std::string_view what, int expected);
    // `count` numbers after the key; errors name the key and what was expected.
    std::array<double, 3> ReadReals(const Line& line, int count);
    glm::vec3 ReadVec3(const Line& line);
    float ReadReal(const Line& line);
    // `count` integers after the key.
    std::array<int, 2> ReadInts(const Line& line, int count, std::string_view expected);
    void WarnExtraTokens(const Line& line, size_t used);

    // Records a key; a second use in the same block or frame is an error.
    void MarkSeen(KeySet& seen, const Line& line, std::string_view key, std::string_view block);
    // Missing required keys are reported at the block's (or frame's) header line.
    void RequireKeys(const KeySet& seen, std::initializer_list<const char*> keys,
                     const Line& header, std::string_view block);
    // A key the block does not define: other forks' extensions or typos, warned and skipped.
    void IgnoreKey(const Line& line, std::string_view block);

    Diagnostics diag_;
    std::string baseDir_;
    std::vector<Line> lines_;
    Scene scene_;
    int cameraLine_ = 0;  // line of the CAMERA header, 0 until one is seen
    std::vector<ObjectSource> objectSources_;
};

}  // namespace aperture
