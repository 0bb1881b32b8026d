// The '|'-separated tables of validation/references/ (manifest.txt, gpu/manifest.txt), for the
// tests that read them.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace aperture::validation {

inline std::string TrimField(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

/// One row of trimmed fields per line that is neither blank nor a '#' comment.
inline std::vector<std::vector<std::string>> ReadReferenceTable(const std::filesystem::path& path) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
        if (TrimField(line).empty() || line[0] == '#')
            continue;
        std::vector<std::string> fields;
        std::stringstream ss(line);
        for (std::string field; std::getline(ss, field, '|');)
            fields.push_back(TrimField(field));
        rows.push_back(fields);
    }
    return rows;
}

}  // namespace aperture::validation
