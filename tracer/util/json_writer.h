// A small streaming JSON writer for the render statistics files: pretty-printed, strict
// (non-finite numbers become null), and checked so a misnested document fails loudly in
// tests instead of producing a file other tools cannot parse.
#pragma once

#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace aperture {

/// Builds a document into a string. Inside an object every value must be preceded by
/// Key(); misuse (a value without a key, a stray End, a second top-level value) throws
/// std::logic_error. Output uses 2-space indent, "key": value, and {} / [] for empty
/// containers; doubles use the shortest text that reads back to the same value.
class JsonWriter {
public:
    JsonWriter& BeginObject();
    JsonWriter& EndObject();
    JsonWriter& BeginArray();
    JsonWriter& EndArray();
    JsonWriter& Key(std::string_view name);

    JsonWriter& Value(double v);
    JsonWriter& Value(int64_t v);
    JsonWriter& Value(uint64_t v);
    JsonWriter& Value(bool v);
    JsonWriter& Value(std::string_view v);
    JsonWriter& Value(const char* v) { return Value(std::string_view(v)); }
    JsonWriter& Value(const std::string& v) { return Value(std::string_view(v)); }
    // Other integer types (int, size_t, long long) would be ambiguous between the 64-bit
    // overloads; route them by signedness.
    template <std::integral T>
    requires(!std::same_as<T, bool> && !std::same_as<T, int64_t> &&
             !std::same_as<T, uint64_t>) JsonWriter& Value(T v) {
        if constexpr (std::is_signed_v<T>)
            return Value(static_cast<int64_t>(v));
        else
            return Value(static_cast<uint64_t>(v));
    }
    JsonWriter& Null();

    /// Key(name) followed by Value(v).
    template <typename T>
    JsonWriter& Field(std::string_view name, const T& v) {
        Key(name);
        return Value(v);
    }

    /// True once one complete top-level value has been written.
    bool Complete() const { return done_; }

    /// The finished document followed by a newline; throws std::logic_error if incomplete.
    std::string Text() const;

    /// `s` as a quoted JSON string literal.
    static std::string Quote(std::string_view s);

private:
    struct Level {
        bool isObject;
        int count = 0;            // values written at this level
        bool keyPending = false;  // Key() seen, value not yet
    };

    void BeforeValue(const char* what);
    void Scalar(const char* what, std::string_view text);
    void Begin(bool isObject, char open);
    void End(bool isObject, char close);
    void Newline();

    std::string out_;
    std::vector<Level> stack_;
    bool done_ = false;
};

}  // namespace aperture
