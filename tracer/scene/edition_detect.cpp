#include <initializer_list>
#include <string>
#include <vector>

#include "tracer/scene/edition.h"

namespace aperture {
namespace {

bool IsBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

bool EndsWithJson(std::string_view name) {
    if (name.size() < 5)
        return false;
    std::string ext(name.substr(name.size() - 5));
    for (char& c : ext)
        c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return ext == ".json";
}

// The first whitespace-separated word of each line, comments (`//`) removed: enough to see
// which keys a file uses without tokenizing it (detection must not fail on bad bytes).
struct KeyCensus {
    bool lookAt = false, view = false, frame = false, depth = false;
    bool tenLineMaterialKey = false;  // SCATTER, ABSCOEFF or RSCTCOEFF
    bool material = false;
};

KeyCensus CountKeys(std::string_view text) {
    KeyCensus census;
    size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && IsBlank(text[i]))
            ++i;
        size_t end = i;
        while (end < text.size() && !IsBlank(text[end]) && text[end] != '\n')
            ++end;
        std::string_view word = text.substr(i, end - i);
        if (const size_t comment = word.find("//"); comment != std::string_view::npos)
            word = word.substr(0, comment);
        census.lookAt |= word == "LOOKAT";
        census.view |= word == "VIEW";
        census.frame |= word == "frame";
        census.depth |= word == "DEPTH";
        census.material |= word == "MATERIAL";
        census.tenLineMaterialKey |= word == "SCATTER" || word == "ABSCOEFF" || word == "RSCTCOEFF";
        i = text.find('\n', end);
        if (i == std::string_view::npos)
            break;
        ++i;
    }
    return census;
}

}  // namespace

const char* const kEditionChoices = "2013, 2014, 2015, 2016 (2016-2023) or json (2024 on)";

std::string_view EditionName(Edition edition) {
    switch (edition) {
        case Edition::Cis2014:
            return "2014";
        case Edition::Cis2015:
            return "2015";
        case Edition::Cis2016:
            return "2016";
        case Edition::Json:
            return "json";
    }
    return "2014";
}

std::string EditionTitle(Edition edition) {
    switch (edition) {
        case Edition::Cis2014:
            return "the 2013-2014 edition";
        case Edition::Cis2015:
            return "the 2015 edition";
        case Edition::Cis2016:
            return "the 2016-2023 edition";
        case Edition::Json:
            return "the JSON edition (2024 on)";
    }
    return "the 2013-2014 edition";
}

std::optional<Edition> ParseEditionName(std::string_view name) {
    if (name == "2013" || name == "2014")
        return Edition::Cis2014;
    if (name == "2015")
        return Edition::Cis2015;
    if (name == "2016" || name == "2016-2023")
        return Edition::Cis2016;
    if (name.size() == 4 && name >= "2017" && name <= "2023")
        return Edition::Cis2016;
    if (name == "json" || name == "JSON" || name == "2024" || name == "2025" || name == "2026")
        return Edition::Json;
    return std::nullopt;
}

EditionGuess DetectEdition(std::string_view text, std::string_view fileName) {
    if (EndsWithJson(fileName))
        return {Edition::Json, "a .json file name: " + EditionTitle(Edition::Json)};
    size_t first = 0;
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        first = 3;
    while (first < text.size() && (IsBlank(text[first]) || text[first] == '\n'))
        ++first;
    if (first < text.size() && text[first] == '{')
        return {Edition::Json, "text starting with '{': " + EditionTitle(Edition::Json)};

    const KeyCensus keys = CountKeys(text);
    const std::string materials = !keys.material            ? ""
                                  : keys.tenLineMaterialKey ? "10-line materials"
                                                            : "7-line materials";
    const auto join = [](std::initializer_list<std::string> parts) {
        std::string s;
        std::vector<std::string> present;
        for (const std::string& p : parts)
            if (!p.empty())
                present.push_back(p);
        for (size_t k = 0; k < present.size(); ++k)
            s += (k == 0 ? "" : k + 1 == present.size() ? " and " : ", ") + present[k];
        return s;
    };
    if (keys.lookAt)
        return {Edition::Cis2016,
                join({materials, "LOOKAT"}) + ": " + EditionTitle(Edition::Cis2016)};
    if (keys.frame || keys.tenLineMaterialKey)
        return {Edition::Cis2014, join({materials, keys.frame ? "frame keyframes" : ""}) + ": " +
                                      EditionTitle(Edition::Cis2014)};
    if (keys.view)
        return {Edition::Cis2015,
                join({materials, keys.depth ? "DEPTH" : "", "VIEW without frame lines"}) + ": " +
                    EditionTitle(Edition::Cis2015)};
    return {Edition::Cis2014, "none of LOOKAT, VIEW, frame lines or 2014 material keys; read as " +
                                  EditionTitle(Edition::Cis2014) + ", Aperture's own"};
}

}  // namespace aperture
