// Internal to the text scene parser: the state shared by parser.cpp (driver, value readers,
// whole-scene checks), parser_blocks.cpp (MATERIAL and OBJECT blocks) and parser_camera.cpp.
// One reader serves the 2014, 2015 and 2016-2023 editions; `edition_` decides what a block
// must hold (docs/scene-editions.md).
#pragma once

#include <array>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tracer/scene/parser.h"
#include "tracer/scene/tokenizer.h"

namespace aperture {

/// "frame 2 of OBJECT 1", for messages.
inline std::string FrameName(size_t index, std::string_view block) {
    return "frame " + std::to_string(index) + " of " + std::string(block);
}

class SceneParser {
public:
    SceneParser(std::string_view text, const std::string& fileName, const std::string& baseDir,
                const ParseOptions& options, Edition edition);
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
    void ParseMaterialBlock(size_t begin, size_t end, int id);
    void CheckMaterialProbabilities(const KeySet& seen, const Line& header,
                                    const std::string& block, Material& m);
    void ParseCamera(size_t begin, size_t end);
    void ParseObject(size_t begin, size_t end);
    // The type line; false when it is `mesh`/`obj` whose path comes in a later key line.
    bool ParseObjectType(const Line& line, Object& object);
    void SetMeshPath(const Line& line, const Token& first, std::string_view written,
                     Object& object);
    void CheckScene();

    // Header `NAME <id>` whose id must be `expected` (ids count 0, 1, 2, ... in file order).
    // nullopt when it is out of order: tolerated, the block is then skipped as the base did.
    std::optional<int> ReadHeaderId(const Line& header, std::string_view what, int expected);
    // `count` numbers after the key; errors name the key and what was expected. Commas between
    // values and `1.5.5` are repaired in tolerant mode. *tokens (if given) receives the
    // value tokens, for messages about the values.
    std::array<double, 3> ReadReals(const Line& line, int count,
                                    std::array<Token, 3>* tokens = nullptr);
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
    /// Warns that the line's key is ignored; `known` (the block's keys) gives a "did you mean".
    void IgnoreKey(const Line& line, std::string_view block,
                   const std::vector<std::string>& known = {});

    bool TextEditionHasFrames() const { return edition_ == Edition::Cis2014; }

    Diagnostics diag_;
    Edition edition_;
    // Materials that could not be read in tolerant mode: the error, raised only if an object
    // uses the material (an unused material never stops a file).
    std::map<int, std::string> unreadableMaterials_;
    std::string baseDir_;
    std::vector<Line> lines_;
    Scene scene_;
    int cameraLine_ = 0;  // line of the CAMERA header, 0 until one is seen
    std::vector<ObjectSource> objectSources_;
};

}  // namespace aperture
