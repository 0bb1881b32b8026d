// Line splitting, tokens and diagnostics for the 2014 scene format. The format is line
// based: every line is a key followed by whitespace-separated values, so the parser works on
// content lines (blank and comment-only lines dropped) whose tokens remember their columns.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tracer/scene/scene.h"

namespace aperture {

struct Token {
    std::string_view text;  // views into the scene text, which outlives the tokens
    int column = 0;         // 1-based, in code points (a tab is one column)
};

/// One line with at least one token after `//` comments are removed.
struct Line {
    int number = 0;  // 1-based
    std::vector<Token> tokens;

    const Token& Key() const { return tokens.front(); }
};

/// Splits `text` into content lines. Accepts \n, \r\n and lone \r endings, a UTF-8 byte order
/// mark and a missing final newline. `//` starts a comment anywhere on a line. Throws
/// SceneError ("not a text scene file") on NUL bytes or invalid UTF-8.
std::vector<Line> TokenizeSceneText(std::string_view text, const std::string& fileName);

/// "FILE:LINE:COL: SEVERITY: MESSAGE", the one format of every scene diagnostic.
std::string FormatDiagnostic(const std::string& file, int line, int column,
                             std::string_view severity, std::string_view message);

/// `s` in single quotes, for naming tokens and keys in messages.
std::string Quoted(std::string_view s);

/// Collects warnings for one file and raises errors; in strict mode a warning is an error with
/// the same text.
class Diagnostics {
  public:
    Diagnostics(std::string fileName, bool strict) : file_(std::move(fileName)), strict_(strict) {}

    [[noreturn]] void Error(int line, int column, std::string_view message) const;
    [[noreturn]] void Error(const Line& line, const Token& token, std::string_view message) const {
        Error(line.number, token.column, message);
    }
    void Warn(int line, int column, std::string_view message);
    void Warn(const Line& line, const Token& token, std::string_view message) {
        Warn(line.number, token.column, message);
    }

    SourceLoc Loc(const Line& line, const Token& token) const {
        return SourceLoc{file_, line.number, token.column};
    }
    const std::string& file() const { return file_; }
    /// The warnings in file order (some are only found when the whole scene is read).
    std::vector<std::string> TakeWarnings();

  private:
    std::string file_;
    bool strict_ = false;
    struct Warning {
        int line = 0;
        int column = 0;
        std::string text;
    };
    std::vector<Warning> warnings_;
};

/// Whole-token number parsing: the token must be a finite decimal number such as `.63`, `-0`,
/// `1e-3` or `+2`. Rejects `1.5.5`, `1e`, `nan`, `inf`, hex and values past float range,
/// which atof (the base code) would have read silently as something else.
std::optional<double> ParseReal(std::string_view token);
/// Whole-token decimal integer (optional sign) within int range; `800.5` is rejected.
std::optional<int> ParseInt(std::string_view token);

}  // namespace aperture
