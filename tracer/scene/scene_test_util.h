// Test helpers for the scene parser: a minimal valid scene whose line numbers the tests rely
// on, line edits that keep that numbering, and a check for an error at an exact line:col.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tracer/scene/parser.h"

namespace aperture::testing_util {

// Line numbers and value columns are cited by the tests, e.g. TRANS values at 27:7, 27:9, 27:11.
inline const std::string kMinimalScene =
    "MATERIAL 0\n"      // 1
    "RGB 1 1 1\n"       // 2
    "SPECEX 0\n"        // 3
    "SPECRGB 1 1 1\n"   // 4
    "REFL 0\n"          // 5
    "REFR 0\n"          // 6
    "REFRIOR 0\n"       // 7
    "SCATTER 0\n"       // 8
    "ABSCOEFF 0 0 0\n"  // 9
    "RSCTCOEFF 0\n"     // 10
    "EMITTANCE 0\n"     // 11
    "\n"                // 12
    "CAMERA\n"          // 13
    "RES 800 600\n"     // 14
    "FOVY 25\n"         // 15
    "ITERATIONS 16\n"   // 16
    "FILE out.png\n"    // 17
    "frame 0\n"         // 18
    "EYE 0 4.5 12\n"    // 19
    "VIEW 0 0 -1\n"     // 20
    "UP 0 1 0\n"        // 21
    "\n"                // 22
    "OBJECT 0\n"        // 23
    "cube\n"            // 24
    "material 0\n"      // 25
    "frame 0\n"         // 26
    "TRANS 1 2 3\n"     // 27
    "ROTAT 0 0 90\n"    // 28
    "SCALE 1 2 3\n";    // 29

inline std::vector<std::string> SplitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

inline std::string JoinLines(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines)
        text += line + "\n";
    return text;
}

/// `text` with 1-based line `number` replaced by `replacement` (which may hold several lines).
/// An empty replacement blanks the line, which keeps the numbering of the lines below.
inline std::string WithLine(const std::string& text, int number, const std::string& replacement) {
    std::vector<std::string> lines = SplitLines(text);
    EXPECT_GE(number, 1);
    EXPECT_LE(number, int(lines.size()));
    lines.at(size_t(number - 1)) = replacement;
    return JoinLines(lines);
}

inline Scene Parse(const std::string& text, ParseOptions options = {}) {
    return ParseSceneText(text, "t.txt", "", options);
}

/// Passes when parsing fails with "t.txt:LINE:COL: error: ..." containing `phrase`.
inline ::testing::AssertionResult FailsAt(const std::string& text, const std::string& lineCol,
                                          const std::string& phrase, ParseOptions options = {},
                                          const std::string& baseDir = "") {
    try {
        ParseSceneText(text, "t.txt", baseDir, options);
    } catch (const SceneError& e) {
        const std::string what = e.what();
        const std::string prefix = "t.txt:" + lineCol + ": error: ";
        if (what.rfind(prefix, 0) != 0)
            return ::testing::AssertionFailure()
                   << "expected prefix '" << prefix << "', got '" << what << "'";
        if (what.find(phrase) == std::string::npos)
            return ::testing::AssertionFailure()
                   << "expected '" << phrase << "' in '" << what << "'";
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "parsed without error; expected an error at " << lineCol;
}

}  // namespace aperture::testing_util
