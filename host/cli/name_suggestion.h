// name_suggestion.h — "did you mean": the known name closest to a misspelt one.
#pragma once

#include <string>
#include <vector>

namespace eclair {

// Edits (insertions, deletions, substitutions, swaps of neighbours) from a to b.
std::size_t editDistance(const std::string& a, const std::string& b);

// The name in `known` closest to `typed`: the only one `typed` is a prefix of, else the nearest
// within max(1, length / 3) edits (ties: the first). "" when none is close.
std::string closestName(const std::string& typed, const std::vector<std::string>& known);

// "; did you mean 'render'?" for closestName's answer, "" when there is none.
std::string didYouMean(const std::string& typed, const std::vector<std::string>& known);

}  // namespace eclair
