#include "cli/name_suggestion.h"

#include <algorithm>
#include <cstddef>

namespace eclair {

std::size_t editDistance(const std::string& a, const std::string& b) {
    // Optimal string alignment: Levenshtein plus transpositions of adjacent characters.
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[n][m];
}

std::string closestName(const std::string& typed, const std::vector<std::string>& known) {
    if (typed.empty()) return "";
    std::vector<std::string> extending;
    for (const std::string& name : known) {
        if (name.size() > typed.size() && name.compare(0, typed.size(), typed) == 0) extending.push_back(name);
    }
    if (extending.size() == 1) return extending.front();
    const std::size_t limit = std::max<std::size_t>(1, typed.size() / 3);
    std::string best;
    std::size_t bestDistance = limit + 1;
    for (const std::string& name : known) {
        const std::size_t distance = editDistance(typed, name);
        if (distance < bestDistance) {
            best = name;
            bestDistance = distance;
        }
    }
    return best;
}

std::string didYouMean(const std::string& typed, const std::vector<std::string>& known) {
    const std::string name = closestName(typed, known);
    return name.empty() ? "" : "; did you mean '" + name + "'?";
}

}  // namespace eclair
