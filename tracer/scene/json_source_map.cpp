#include "tracer/scene/json_source_map.h"

#include <algorithm>

namespace aperture {
namespace {

bool IsJsonSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

struct Container {
    bool isObject = false;
    std::string pointer;   // of the container itself
    std::string key;       // object: the last key read
    int index = 0;         // array: the element being read
    bool wantKey = false;  // object: a key comes next
};

}  // namespace

std::string JsonPointerChild(std::string_view parent, std::string_view key) {
    std::string out(parent);
    out += '/';
    for (char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

JsonPosition PositionOfByte(std::string_view text, size_t offset) {
    JsonPosition p;
    for (size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++p.line;
            p.column = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
            ++p.column;
        }
    }
    return p;
}

JsonSourceMap MapJsonSource(std::string_view text) {
    JsonSourceMap map;
    map.cleaned.assign(text);
    std::vector<Container> stack;
    JsonPosition pos;
    size_t i = 0;
    // Moves to byte `to`, keeping `pos` up to date.
    const auto advance = [&](size_t to) {
        for (; i < to && i < text.size(); ++i) {
            if (text[i] == '\n') {
                ++pos.line;
                pos.column = 1;
            } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
                ++pos.column;
            }
        }
    };
    const auto blank = [&](size_t from, size_t to) {
        for (size_t k = from; k < to && k < text.size(); ++k)
            if (map.cleaned[k] != '\n')
                map.cleaned[k] = ' ';
    };
    const auto valuePointer = [&]() -> std::string {
        if (stack.empty())
            return "";
        const Container& top = stack.back();
        return top.isObject ? JsonPointerChild(top.pointer, top.key)
                            : JsonPointerChild(top.pointer, std::to_string(top.index));
    };
    // A comment or whitespace run starting at `k`: where it ends.
    const auto skipSpaceAndComments = [&](size_t k, bool record) {
        while (k < text.size()) {
            if (IsJsonSpace(text[k])) {
                ++k;
            } else if (text[k] == '/' && k + 1 < text.size() &&
                       (text[k + 1] == '/' || text[k + 1] == '*')) {
                const bool line = text[k + 1] == '/';
                size_t end = line ? text.find('\n', k) : text.find("*/", k + 2);
                end = end == std::string_view::npos ? text.size() : end + (line ? 0 : 2);
                if (record) {
                    map.repairs.push_back({PositionOfByte(text, k), "comment"});
                    blank(k, end);
                }
                k = end;
            } else {
                break;
            }
        }
        return k;
    };
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        i = 3;
    while (i < text.size()) {
        const size_t next = skipSpaceAndComments(i, true);
        advance(next);
        if (i >= text.size())
            break;
        const char c = text[i];
        if (c == '"') {
            size_t end = i + 1;
            while (end < text.size() && text[end] != '"')
                end += text[end] == '\\' ? 2 : 1;
            const std::string_view content = text.substr(i + 1, std::min(end, text.size()) - i - 1);
            if (!stack.empty() && stack.back().isObject && stack.back().wantKey) {
                stack.back().key.assign(content);
                stack.back().wantKey = false;
            } else {
                map.values.emplace(valuePointer(), pos);
            }
            advance(end + 1);
        } else if (c == '{' || c == '[') {
            const std::string pointer = valuePointer();
            map.values.emplace(pointer, pos);
            stack.push_back({c == '{', pointer, "", 0, c == '{'});
            advance(i + 1);
        } else if (c == '}' || c == ']') {
            if (!stack.empty())
                stack.pop_back();
            advance(i + 1);
        } else if (c == ',') {
            const size_t after = skipSpaceAndComments(i + 1, false);
            if (after < text.size() && (text[after] == '}' || text[after] == ']')) {
                map.repairs.push_back({pos, "trailing comma"});
                blank(i, i + 1);
            } else if (!stack.empty()) {
                if (stack.back().isObject)
                    stack.back().wantKey = true;
                else
                    ++stack.back().index;
            }
            advance(i + 1);
        } else if (c == ':') {
            advance(i + 1);
        } else {  // a number, true, false, null or garbage: up to the next delimiter
            map.values.emplace(valuePointer(), pos);
            size_t end = i;
            while (end < text.size() && !IsJsonSpace(text[end]) && text[end] != ',' &&
                   text[end] != '}' && text[end] != ']' && text[end] != ':' && text[end] != '"')
                ++end;
            advance(std::max(end, i + 1));
        }
    }
    return map;
}

}  // namespace aperture
