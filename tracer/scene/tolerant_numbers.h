// Numbers as real scene files wrote them: `RGB 0.75, 0.5, 0.5` (commas between values) and
// `TRANS 2 1.5.5 -3` (a doubled decimal point, which atof, the base code's reader, read as
// 1.5). The tolerant reader repairs both where one reading is the only sensible one.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "tracer/scene/tokenizer.h"

namespace aperture {

struct ValueTokens {
    std::vector<Token> values;  // the tokens after the key, commas split off
    int firstCommaColumn = 0;   // 0 when the line has no comma
};

/// The values of `line` (its tokens after the key), with commas treated as separators:
/// "0.75," gives "0.75" and "1,2,3" gives three values, at their own columns. Empty pieces
/// (",," or a lone ",") are dropped.
ValueTokens SplitValueTokens(const Line& line);

/// A number with one doubled decimal point, DIGITS.DIGITS.DIGITS with an optional sign
/// (`1.5.5`): the value of what precedes the second point (1.5), as atof read it. Anything
/// else (`1..5`, `1.5.5.5`, `1.5e2.5`, `.5.5`) has no single reading: nullopt.
std::optional<double> ParseDoubledPoint(std::string_view token);

}  // namespace aperture
