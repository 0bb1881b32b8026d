// The names of an enumerated choice, written once beside its enum: the command line parses
// them, the usage text lists them, logs and stats files print them, and the value is the one
// the shaders see (gpu::kSampler*, gpu::kCompaction*, ...), so a choice keeps one name from the
// flag to the kernel.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace aperture {

template <typename T>
struct NamedChoice {
    std::string_view name;
    T value;
};

/// The value called `name`, if any.
template <typename T, size_t N>
constexpr std::optional<T> FindChoice(const std::array<NamedChoice<T>, N>& choices,
                                      std::string_view name) {
    for (const NamedChoice<T>& c : choices) {
        if (c.name == name)
            return c.value;
    }
    return std::nullopt;
}

/// The name of `value`, or "?" for a value outside the list.
template <typename T, size_t N>
constexpr const char* ChoiceName(const std::array<NamedChoice<T>, N>& choices, T value) {
    for (const NamedChoice<T>& c : choices) {
        if (c.value == value)
            return c.name.data();
    }
    return "?";
}

/// "a, b or c", as error messages and the usage text list them.
template <typename T, size_t N>
std::string JoinChoiceNames(const std::array<NamedChoice<T>, N>& choices) {
    std::string out;
    for (size_t i = 0; i < N; ++i) {
        if (i > 0)
            out += i + 1 == N ? " or " : ", ";
        out += choices[i].name;
    }
    return out;
}

}  // namespace aperture
