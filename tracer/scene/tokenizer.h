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

/// What makes warnings repeats of one another: scenes written for other forks repeat the same
/// ignored key in every block (a 2013 scene gave 57 warnings), so each kind is shown once.
struct WarningKind {
    std::string key;      // warnings with the same non-empty key are one kind; "" never groups
    std::string summary;  // the kind in a few words, for the note: "'MAP' in OBJECT blocks ignored"
};

/// Collects warnings for one file and raises errors; in strict mode a warning is an error with
/// the same text.
class Diagnostics {
public:
    Diagnostics(std::string fileName, bool strict) : file_(std::move(fileName)), strict_(strict) {}

    [[noreturn]] void Error(int line, int column, std::string_view message) const;
    [[noreturn]] void Error(const Line& line, const Token& token, std::string_view message) const {
        Error(line.number, token.column, message);
    }
    void Warn(int line, int column, std::string_view message, WarningKind kind = {});
    void Warn(const Line& line, const Token& token, std::string_view message,
              WarningKind kind = {}) {
        Warn(line.number, token.column, message, std::move(kind));
    }

    /// What the format does not allow but real files have: in strict mode the error `problem`;
    /// otherwise a warning "problem; fix (an error with --strict)", where `fix` says what was
    /// done instead ("clamped to 1").
    void Tolerate(int line, int column, std::string_view problem, std::string_view fix,
                  WarningKind kind = {});
    void Tolerate(const Line& line, const Token& token, std::string_view problem,
                  std::string_view fix, WarningKind kind = {}) {
        Tolerate(line.number, token.column, problem, fix, std::move(kind));
    }
    /// Information that is no warning (the edition read, where a mesh was found); line 0 gives
    /// "FILE: note: ...".
    void Note(int line, int column, std::string_view message);
    std::vector<std::string> TakeNotes() { return std::move(notes_); }
    bool strict() const { return strict_; }

    SourceLoc Loc(const Line& line, const Token& token) const {
        return SourceLoc{file_, line.number, token.column};
    }
    const std::string& file() const { return file_; }
    /// The warnings in file order (some are only found when the whole scene is read), each kind
    /// once at its first position; then, per repeated kind, a note "FILE:LINE:COL: note: SUMMARY
    /// N times, first here; N-1 repeats not shown (last at line L)" at the first one, and a last
    /// note "FILE: note: K repeated warnings not shown (...)" with the total.
    /// *repeats (if given) receives K.
    std::vector<std::string> TakeWarnings(int* repeats = nullptr);

private:
    std::string file_;
    bool strict_ = false;
    struct Warning {
        int line = 0;
        int column = 0;
        std::string text;
        WarningKind kind;
    };
    std::vector<Warning> warnings_;
    std::vector<std::string> notes_;
};

/// Whole-token number parsing: the token must be a finite decimal number such as `.63`, `-0`,
/// `1e-3` or `+2`. Rejects `1.5.5`, `1e`, `nan`, `inf`, hex and values past float range,
/// which atof (the base code) would have read silently as something else.
std::optional<double> ParseReal(std::string_view token);
/// Whole-token decimal integer (optional sign) within int range; `800.5` is rejected.
std::optional<int> ParseInt(std::string_view token);

}  // namespace aperture
