// Console messages for the command-line tools. Warnings always reach stderr; Info is the
// chatter that --quiet turns off.
#pragma once

#include <string>

namespace aperture {

/// Silences Info (not Warning) for the whole process.
void SetQuiet(bool quiet);
bool IsQuiet();

/// "warning: <message>\n" on stderr, even when quiet.
void Warning(const std::string& message);

/// "<message>\n" on stderr unless quiet.
void Info(const std::string& message);

}  // namespace aperture
