// Suggestions for a mistyped word (a flag, a subcommand, a scene key): the nearest candidate by
// edit distance, when it is near enough to be a typo.
#pragma once

#include <string>
#include <vector>

namespace aperture {

/// Levenshtein distance (insertions, deletions, substitutions).
size_t EditDistance(const std::string& a, const std::string& b);

/// The candidate nearest `word`, if it is within a third of the word's length (at least one
/// edit, at most three); else "".
std::string NearestWord(const std::string& word, const std::vector<std::string>& candidates);

/// " (did you mean NEAREST?)", or "" when no candidate is near.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace aperture
