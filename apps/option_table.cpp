#include "apps/option_table.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace aperture {

namespace {

// Usage lines put the help text in this column, as the hand-written usage always did.
constexpr size_t kHelpColumn = 25;

const Option* Find(const std::vector<Option>& options, const std::string& arg) {
    for (const Option& o : options) {
        if (arg == o.flag || (!o.alias.empty() && arg == o.alias))
            return &o;
    }
    return nullptr;
}

}  // namespace

void ParseArguments(const std::vector<Option>& options, const std::vector<std::string>& args,
                    const std::function<void(const std::string&)>& positional) {
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const Option* option = Find(options, a);
        if (!option) {
            if (a.size() > 1 && a[0] == '-') {
                std::vector<std::string> flags;
                for (const Option& o : options)
                    flags.push_back(o.flag);
                throw UsageError("unknown option '" + a + "'" + DidYouMean(a, flags));
            }
            if (!positional)
                throw UsageError("unexpected argument '" + a + "'");
            positional(a);
            continue;
        }
        if (option->metavar.empty()) {
            option->set("");
            continue;
        }
        if (i + 1 >= args.size())
            throw UsageError(a + " needs a value (" + option->metavar + ")");
        option->set(args[++i]);
    }
}

bool WantsHelp(const std::vector<std::string>& args) {
    return std::find(args.begin(), args.end(), "--help") != args.end() ||
           std::find(args.begin(), args.end(), "-h") != args.end();
}

int ReportUsageError(const std::string& command, const UsageError& e) {
    std::fprintf(stderr, "aperture: error: %s\nsee 'aperture %s --help'\n", e.what(),
                 command.c_str());
    return 2;
}

std::string FormatOptions(const std::vector<Option>& options) {
    std::string out;
    for (const Option& o : options) {
        // A short alias ("-o") leads; a long one is an old name, which the help text mentions.
        const bool shortAlias = !o.alias.empty() && o.alias.rfind("--", 0) != 0;
        std::string head = "  " + (shortAlias ? o.alias + ", " : "") + o.flag;
        if (!o.metavar.empty())
            head += " " + o.metavar;
        // A long head gets its own line; the help starts on the next.
        head += head.size() + 1 <= kHelpColumn ? std::string(kHelpColumn - head.size(), ' ')
                                               : "\n" + std::string(kHelpColumn, ' ');
        out += head;
        for (size_t b = 0; b <= o.help.size();) {
            const size_t e = std::min(o.help.find('\n', b), o.help.size());
            if (b > 0)
                out += std::string(kHelpColumn, ' ');
            out += o.help.substr(b, e - b) + "\n";
            b = e + 1;
        }
    }
    return out;
}

int64_t ParseIntegerFlag(const std::string& flag, const std::string& text, int64_t min,
                         int64_t max) {
    int64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < min || value > max) {
        throw UsageError(flag + " expects an integer in [" + std::to_string(min) + ", " +
                         std::to_string(max) + "], got '" + text + "'");
    }
    return value;
}

double ParseSecondsFlag(const std::string& flag, const std::string& text) {
    size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !(value > 0.0) || value > 1e9) {
        throw UsageError(flag + " expects a positive number of seconds, got '" + text + "'");
    }
    return value;
}

void ParseResolutionFlag(const std::string& flag, const std::string& text, int* width,
                         int* height) {
    const size_t x = text.find('x');
    if (x == std::string::npos) {
        throw UsageError(flag + " expects WxH (e.g. 800x600), got '" + text + "'");
    }
    *width = int(ParseIntegerFlag(flag, text.substr(0, x), 1, 16384));
    *height = int(ParseIntegerFlag(flag, text.substr(x + 1), 1, 16384));
}

}  // namespace aperture
