#pragma once
// Text helpers: edit distance and "did you mean" suggestions for misspelt names.
#include <string>
#include <string_view>
#include <vector>

namespace mlf {

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidates nearest to `word`, best first; at most `max_count`, and only those within a
// distance that makes a typo plausible (a third of the word's length, at least 2).
std::vector<std::string> nearest_names(std::string_view word, const std::vector<std::string>& candidates,
                                       std::size_t max_count = 3);

// " (did you mean 'a' or 'b'?)" or "" when nothing is near.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

std::vector<std::string> split(std::string_view text, char separator);
std::string join(const std::vector<std::string>& parts, std::string_view separator);

}  // namespace mlf
