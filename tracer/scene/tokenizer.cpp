#include "tracer/scene/tokenizer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>

#include "tracer/scene/parser.h"

namespace aperture {
namespace {

// Length of the well-formed UTF-8 sequence starting at s[i], or 0 if it is not one
// (overlong forms, surrogates and code points past U+10FFFF included).
size_t Utf8SequenceLength(std::string_view s, size_t i) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    if (c < 0x80)
        return 1;
    size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
        n = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        if (c == 0xE0)
            lo = 0xA0;
        if (c == 0xED)
            hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        if (c == 0xF0)
            lo = 0x90;
        if (c == 0xF4)
            hi = 0x8F;
    } else {
        return 0;
    }
    if (i + n > s.size())
        return 0;
    if (byte(i + 1) < lo || byte(i + 1) > hi)
        return 0;
    for (size_t k = 2; k < n; ++k)
        if (byte(i + k) < 0x80 || byte(i + k) > 0xBF)
            return 0;
    return n;
}

bool IsSpace(char c) {
    return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

}  // namespace

std::string FormatDiagnostic(const std::string& file, int line, int column,
                             std::string_view severity, std::string_view message) {
    std::string s = file;
    s += ':' + std::to_string(line) + ':' + std::to_string(column) + ": ";
    s += severity;
    s += ": ";
    s += message;
    return s;
}

std::string Quoted(std::string_view s) {
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) about "'" + std::string(s).
    std::string q;
    q.reserve(s.size() + 2);
    q += '\'';
    q += s;
    q += '\'';
    return q;
}

void Diagnostics::Error(int line, int column, std::string_view message) const {
    throw SceneError(FormatDiagnostic(file_, line, column, "error", message));
}

void Diagnostics::Warn(int line, int column, std::string_view message, WarningKind kind) {
    if (strict_)
        Error(line, column, message);
    warnings_.push_back(
        {line, column, FormatDiagnostic(file_, line, column, "warning", message), std::move(kind)});
}

void Diagnostics::Tolerate(int line, int column, std::string_view problem, std::string_view fix,
                           WarningKind kind) {
    if (strict_)
        Error(line, column, problem);
    std::string text(problem);
    text += "; ";
    text += fix;
    text += " (an error with --strict)";
    warnings_.push_back(
        {line, column, FormatDiagnostic(file_, line, column, "warning", text), std::move(kind)});
}

void Diagnostics::Note(int line, int column, std::string_view message) {
    if (line <= 0)
        notes_.push_back(file_ + ": note: " + std::string(message));
    else
        notes_.push_back(FormatDiagnostic(file_, line, column, "note", message));
}

std::vector<std::string> Diagnostics::TakeWarnings(int* repeats) {
    std::stable_sort(warnings_.begin(), warnings_.end(), [](const Warning& a, const Warning& b) {
        return a.line != b.line ? a.line < b.line : a.column < b.column;
    });
    struct Group {
        const Warning* first = nullptr;
        const Warning* last = nullptr;
        int count = 0;
    };
    std::vector<Group> groups;  // repeated kinds in order of first appearance
    std::map<std::string, size_t, std::less<>> groupOf;
    std::vector<std::string> texts;
    for (const Warning& w : warnings_) {
        if (w.kind.key.empty()) {
            texts.push_back(w.text);
            continue;
        }
        const auto [it, isNew] = groupOf.try_emplace(w.kind.key, groups.size());
        if (isNew) {
            groups.push_back({&w, &w, 0});
            texts.push_back(w.text);
        }
        Group& g = groups[it->second];
        g.last = &w;
        ++g.count;
    }
    int suppressed = 0;
    for (const Group& g : groups) {
        if (g.count == 1)
            continue;
        suppressed += g.count - 1;
        texts.push_back(FormatDiagnostic(
            file_, g.first->line, g.first->column, "note",
            g.first->kind.summary + " " + std::to_string(g.count) + " times, first here; " +
                std::to_string(g.count - 1) + " repeat" + (g.count == 2 ? "" : "s") +
                " not shown (last at line " + std::to_string(g.last->line) + ")"));
    }
    if (suppressed > 0)
        texts.push_back(file_ + ": note: " + std::to_string(suppressed) + " repeated warning" +
                        (suppressed == 1 ? "" : "s") +
                        " not shown (each kind is listed once above; --strict stops at the "
                        "first)");
    warnings_.clear();
    if (repeats)
        *repeats = suppressed;
    return texts;
}

std::vector<Line> TokenizeSceneText(std::string_view text, const std::string& fileName) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);  // UTF-8 BOM (Notepad)
    std::vector<Line> lines;
    Line current;
    current.number = 1;
    int column = 1;
    bool inComment = false;
    size_t tokenStart = std::string_view::npos;
    int tokenColumn = 0;

    const auto endToken = [&](size_t end) {
        if (tokenStart == std::string_view::npos)
            return;
        current.tokens.push_back({text.substr(tokenStart, end - tokenStart), tokenColumn});
        tokenStart = std::string_view::npos;
    };
    const auto endLine = [&](size_t end) {
        endToken(end);
        if (!current.tokens.empty())
            lines.push_back(std::move(current));
        current = Line{};
    };

    int lineNumber = 1;
    for (size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (c == '\n' || c == '\r') {
            endLine(i);
            i += (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ? 2 : 1;
            current.number = ++lineNumber;
            column = 1;
            inComment = false;
            continue;
        }
        // Validate every byte, comments included: a binary file must not half-parse.
        if (c == '\0')
            throw SceneError(FormatDiagnostic(fileName, lineNumber, column, "error",
                                              "not a text scene file (NUL byte)"));
        const size_t n = Utf8SequenceLength(text, i);
        if (n == 0)
            throw SceneError(FormatDiagnostic(fileName, lineNumber, column, "error",
                                              "not a text scene file (invalid UTF-8)"));
        if (!inComment) {
            if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
                endToken(i);
                inComment = true;
            } else if (IsSpace(c)) {
                endToken(i);
            } else if (tokenStart == std::string_view::npos) {
                tokenStart = i;
                tokenColumn = column;
            }
        }
        i += n;
        ++column;
    }
    endLine(text.size());
    return lines;
}

std::optional<double> ParseReal(std::string_view token) {
    // Only decimal digits, point, exponent and signs: rules out nan, inf and hex forms, which
    // from_chars would accept.
    for (char c : token)
        if (!((c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-'))
            return std::nullopt;
    // from_chars takes no '+'; strip one, but not the sign of "+-1".
    if (!token.empty() && token.front() == '+') {
        token.remove_prefix(1);
        if (token.empty() || token.front() == '+' || token.front() == '-')
            return std::nullopt;
    }
    double value = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size())
        return std::nullopt;
    if (!std::isfinite(value) || std::fabs(value) > double(std::numeric_limits<float>::max()))
        return std::nullopt;
    return value;
}

std::optional<int> ParseInt(std::string_view token) {
    if (!token.empty() && token.front() == '+') {
        token.remove_prefix(1);
        if (token.empty() || token.front() == '+' || token.front() == '-')
            return std::nullopt;
    }
    int value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size())
        return std::nullopt;
    return value;
}

}  // namespace aperture
