// One argument helper for every subcommand: a table of options, each written once with its
// flag, the value it takes, its help text and what it sets. Parsing, the usage text and the
// "did you mean" of an unknown flag all come from the table, so a flag cannot be parsed in one
// place and documented (or defaulted) differently in another.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tracer/render/renderer.h"
#include "tracer/util/did_you_mean.h"
#include "tracer/util/named_choice.h"

namespace aperture {

/// A usage error: the message says what is wrong in one line; main prints it with a pointer to
/// the subcommand's --help and exits 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Option {
    std::string flag;     // "--spp"
    std::string alias;    // "-o", or empty
    std::string metavar;  // "N"; empty for a bare flag, which takes no value
    std::string help;     // the usage text's lines, '\n' between them
    std::function<void(const std::string& value)> set;  // value is "" for a bare flag
    // For the render options: the renderer's support the option needs when given(), and the
    // option as an error message shows it ("--kernel baked"). Empty: every renderer honours it.
    bool RendererSupport::*needs = nullptr;
    std::function<bool()> given;
    std::function<std::string()> shown;
    bool renderOnly = false;  // render's, not view's (an output, a device list, a stats file)
};

/// Parses `args` against `options`; arguments that are not flags go to `positional` (null: an
/// error). Throws UsageError for an unknown flag (with the nearest known one), a missing value,
/// or what an option's setter rejects.
void ParseArguments(const std::vector<Option>& options, const std::vector<std::string>& args,
                    const std::function<void(const std::string&)>& positional);

/// Whether the arguments ask for the subcommand's help (-h or --help anywhere).
bool WantsHelp(const std::vector<std::string>& args);

/// Prints "aperture: error: MESSAGE" and "see 'aperture COMMAND --help'" on stderr; returns
/// the usage exit status, 2.
int ReportUsageError(const std::string& command, const UsageError& e);

/// The options as usage lines: "  --flag METAVAR" padded to a column, then the help text.
std::string FormatOptions(const std::vector<Option>& options);

// Option makers: the value's parsing and its error message, written once for every flag.

/// The whole of `text` as an integer in [min, max], else a UsageError naming `flag`.
int64_t ParseIntegerFlag(const std::string& flag, const std::string& text, int64_t min,
                         int64_t max);
/// A positive number of seconds (at most 1e9), else a UsageError naming `flag`.
double ParseSecondsFlag(const std::string& flag, const std::string& text);
/// "WxH" (each 1..16384), else a UsageError naming `flag`.
void ParseResolutionFlag(const std::string& flag, const std::string& text, int* width, int* height);

template <typename T>
Option IntegerOption(std::string flag, std::string metavar, T* target, int64_t min, int64_t max,
                     std::string help) {
    Option o{.flag = flag, .metavar = std::move(metavar), .help = std::move(help)};
    o.set = [flag, target, min, max](const std::string& v) {
        *target = T(ParseIntegerFlag(flag, v, min, max));
    };
    return o;
}

inline Option FlagOption(std::string flag, bool* target, std::string help) {
    Option o{.flag = std::move(flag), .help = std::move(help)};
    o.set = [target](const std::string&) { *target = true; };
    return o;
}

inline Option TextOption(std::string flag, std::string metavar, std::string* target,
                         std::string help) {
    Option o{.flag = std::move(flag), .metavar = std::move(metavar), .help = std::move(help)};
    o.set = [target](const std::string& v) { *target = v; };
    return o;
}

/// A choice among the names of `choices`; the usage text lists them and the default. `Target`
/// is T or std::optional<T> (unset: a default that depends on the device or the scene).
template <typename T, size_t N, typename Target>
Option ChoiceOption(std::string flag, std::string metavar,
                    const std::array<NamedChoice<T>, N>& choices, Target* target, std::string help,
                    std::string defaultText) {
    Option o{.flag = flag, .metavar = std::move(metavar)};
    const std::string line = "choices: " + JoinChoiceNames(choices);
    const std::string fallback = "(default: " + defaultText + ")";
    // One line of the usage's width, else the default on a line of its own.
    o.help = std::move(help) + "\n" + line + (line.size() + fallback.size() < 66 ? " " : "\n") +
             fallback;
    o.set = [flag, &choices, target](const std::string& v) {
        const std::optional<T> value = FindChoice(choices, v);
        if (!value) {
            std::vector<std::string> names;
            for (const auto& c : choices)
                names.emplace_back(c.name);
            throw UsageError(flag + " expects " + JoinChoiceNames(choices) + ", got '" + v + "'" +
                             DidYouMean(v, names));
        }
        *target = *value;
    };
    return o;
}

}  // namespace aperture
