// Positions in JSON scene text, which nlohmann::json does not keep: a scan of the text that
// records where every value starts, by JSON pointer ("/Materials/light/RGB"), so messages
// about a value name its FILE:LINE:COL. The same scan finds what strict JSON forbids but
// hand-written scene files have (comments, trailing commas) and blanks it out, keeping every
// other byte where it was.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace aperture {

struct JsonPosition {
    int line = 1;
    int column = 1;
};

struct JsonRepair {
    JsonPosition at;
    std::string what;  // "trailing comma", "comment"
};

struct JsonSourceMap {
    std::map<std::string, JsonPosition, std::less<>> values;  // by JSON pointer; "" = the root
    std::string cleaned;              // the text with comments and trailing commas blanked
    std::vector<JsonRepair> repairs;  // what was blanked, in file order
};

/// Scans `text` (which need not be valid JSON: the scan never fails, it only records).
JsonSourceMap MapJsonSource(std::string_view text);

/// Line and column (1-based, in code points) of byte `offset` of `text`.
JsonPosition PositionOfByte(std::string_view text, size_t offset);

/// The JSON pointer of member `key` of the value at `parent` ("~" and "/" escaped).
std::string JsonPointerChild(std::string_view parent, std::string_view key);

}  // namespace aperture
