#include "tracer/util/did_you_mean.h"

#include <algorithm>

namespace aperture {

size_t EditDistance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string NearestWord(const std::string& word, const std::vector<std::string>& candidates) {
    // A typo is a few edits away: up to a third of the word (at least one, at most three), so
    // that "--sp" finds "--spp" but "--x" finds nothing.
    const size_t limit = std::clamp<size_t>(word.size() / 3, 1, 3);
    const std::string* best = nullptr;
    size_t bestDistance = limit + 1;
    for (const std::string& c : candidates) {
        const size_t d = EditDistance(word, c);
        if (d < bestDistance) {
            best = &c;
            bestDistance = d;
        }
    }
    return best ? *best : "";
}

std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates) {
    const std::string nearest = NearestWord(word, candidates);
    return nearest.empty() ? "" : " (did you mean " + nearest + "?)";
}

}  // namespace aperture
