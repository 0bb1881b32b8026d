#include "tracer/util/json_writer.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace aperture {

std::string JsonWriter::Quote(std::string_view s) {
    std::string q;
    q.reserve(s.size() + 2);
    q += '"';
    for (const char ch : s) {
        const unsigned char c = static_cast<unsigned char>(ch);
        switch (c) {
            case '"':
                q += "\\\"";
                break;
            case '\\':
                q += "\\\\";
                break;
            case '\n':
                q += "\\n";
                break;
            case '\r':
                q += "\\r";
                break;
            case '\t':
                q += "\\t";
                break;
            case '\b':
                q += "\\b";
                break;
            case '\f':
                q += "\\f";
                break;
            default:
                if (c < 0x20 || c == 0x7f) {
                    static const char* kHex = "0123456789abcdef";
                    q += "\\u00";
                    q += kHex[c >> 4];
                    q += kHex[c & 15];
                } else {
                    q += ch;  // UTF-8 passes through unchanged
                }
        }
    }
    q += '"';
    return q;
}

void JsonWriter::Newline() {
    out_ += '\n';
    out_.append(2 * stack_.size(), ' ');
}

void JsonWriter::BeforeValue(const char* what) {
    if (done_)
        throw std::logic_error(std::string("JsonWriter: ") + what + " after the document ended");
    if (stack_.empty())
        return;
    Level& top = stack_.back();
    if (top.isObject) {
        if (!top.keyPending)
            throw std::logic_error(std::string("JsonWriter: ") + what +
                                   " in an object without Key()");
        top.keyPending = false;  // Key() already wrote the separator and indent
    } else {
        if (top.count > 0)
            out_ += ',';
        Newline();
    }
    ++top.count;
}

void JsonWriter::Begin(bool isObject, char open) {
    BeforeValue(isObject ? "BeginObject" : "BeginArray");
    out_ += open;
    stack_.push_back({isObject});
}

void JsonWriter::End(bool isObject, char close) {
    const char* what = isObject ? "EndObject" : "EndArray";
    if (stack_.empty() || stack_.back().isObject != isObject)
        throw std::logic_error(std::string("JsonWriter: ") + what +
                               " does not match the open container");
    if (stack_.back().keyPending)
        throw std::logic_error(std::string("JsonWriter: ") + what + " after a Key() without value");
    const bool empty = stack_.back().count == 0;
    stack_.pop_back();
    if (!empty)
        Newline();
    out_ += close;
    if (stack_.empty())
        done_ = true;
}

JsonWriter& JsonWriter::BeginObject() {
    Begin(true, '{');
    return *this;
}
JsonWriter& JsonWriter::EndObject() {
    End(true, '}');
    return *this;
}
JsonWriter& JsonWriter::BeginArray() {
    Begin(false, '[');
    return *this;
}
JsonWriter& JsonWriter::EndArray() {
    End(false, ']');
    return *this;
}

JsonWriter& JsonWriter::Key(std::string_view name) {
    if (stack_.empty() || !stack_.back().isObject)
        throw std::logic_error("JsonWriter: Key(\"" + std::string(name) + "\") outside an object");
    Level& top = stack_.back();
    if (top.keyPending)
        throw std::logic_error("JsonWriter: Key(\"" + std::string(name) +
                               "\") right after another Key()");
    if (top.count > 0)
        out_ += ',';
    Newline();
    out_ += Quote(name);
    out_ += ": ";
    top.keyPending = true;
    return *this;
}

void JsonWriter::Scalar(const char* what, std::string_view text) {
    BeforeValue(what);
    out_ += text;
    if (stack_.empty())
        done_ = true;
}

JsonWriter& JsonWriter::Value(double v) {
    if (!std::isfinite(v))
        return Null();  // JSON has no NaN or Infinity
    char buf[32];
    // Shortest round-trip form, independent of the C locale's decimal separator.
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    Scalar("Value", std::string_view(buf, static_cast<size_t>(r.ptr - buf)));
    return *this;
}

JsonWriter& JsonWriter::Value(int64_t v) {
    Scalar("Value", std::to_string(v));
    return *this;
}
JsonWriter& JsonWriter::Value(uint64_t v) {
    Scalar("Value", std::to_string(v));
    return *this;
}
JsonWriter& JsonWriter::Value(bool v) {
    Scalar("Value", v ? "true" : "false");
    return *this;
}
JsonWriter& JsonWriter::Value(std::string_view v) {
    Scalar("Value", Quote(v));
    return *this;
}
JsonWriter& JsonWriter::Null() {
    Scalar("Null", "null");
    return *this;
}

std::string JsonWriter::Text() const {
    if (!done_)
        throw std::logic_error("JsonWriter: Text() of an unfinished document");
    return out_ + "\n";
}

}  // namespace aperture
