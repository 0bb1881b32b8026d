#include "tracer/scene/tolerant_numbers.h"

namespace aperture {
namespace {

bool AllDigits(std::string_view s) {
    if (s.empty())
        return false;
    for (char c : s)
        if (c < '0' || c > '9')
            return false;
    return true;
}

}  // namespace

ValueTokens SplitValueTokens(const Line& line) {
    ValueTokens out;
    for (size_t k = 1; k < line.tokens.size(); ++k) {
        const Token& token = line.tokens[k];
        size_t start = 0;
        for (size_t i = 0; i <= token.text.size(); ++i) {
            if (i < token.text.size() && token.text[i] != ',')
                continue;
            if (i < token.text.size() && out.firstCommaColumn == 0)
                out.firstCommaColumn = token.column + int(i);
            if (i > start)
                out.values.push_back(
                    {token.text.substr(start, i - start), token.column + int(start)});
            start = i + 1;
        }
    }
    return out;
}

std::optional<double> ParseDoubledPoint(std::string_view token) {
    std::string_view body = token;
    if (!body.empty() && (body.front() == '-' || body.front() == '+'))
        body.remove_prefix(1);
    const size_t first = body.find('.');
    if (first == std::string_view::npos)
        return std::nullopt;
    const size_t second = body.find('.', first + 1);
    if (second == std::string_view::npos)
        return std::nullopt;
    if (!AllDigits(body.substr(0, first)) ||
        !AllDigits(body.substr(first + 1, second - first - 1)) ||
        !AllDigits(body.substr(second + 1)))
        return std::nullopt;
    const std::optional<double> prefix =
        ParseReal(token.substr(0, token.size() - body.size() + second));
    return prefix;
}

}  // namespace aperture
