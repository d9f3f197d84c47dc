// number_check.h — the checks every numeric command-line flag of eclair and eclair-lab passes: the
// whole text is one decimal number (no trailing characters, no NaN, no infinity, nothing that
// overflows) within the flag's range. CLI11 runs them on the text before converting it, so a
// value refused here never reaches the option's variable, and the error reads
// "<program>: error: --flag: expected an integer in [1, 16384], got '2147483648'".
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace eclair {

// `text` whole as a decimal integer (an optional '-' or '+', then digits), when it fits 64 bits.
std::optional<long long> wholeInteger(std::string_view text);
// `text` whole as a finite decimal number ("1.5", "-2e3"); never NaN or infinite.
std::optional<double> wholeNumber(std::string_view text);
// The fields of a list flag's text between `separator`s ("2:32:32" -> "2", "32", "32"); an empty
// text is one empty field.
std::vector<std::string_view> splitFields(std::string_view text, char separator);

// An integer in [min, max].
CLI::Validator integerIn(long long min, long long max);
// One of `allowed` ("expected 1, 2 or 4").
CLI::Validator integerOf(std::vector<long long> allowed);
// A power of two in [min, max].
CLI::Validator powerOfTwoIn(long long min, long long max);
// A finite number in [min, max], or in (min, max] when `minExcluded`.
CLI::Validator numberIn(double min, double max, bool minExcluded = false);
// A finite number >= min.
CLI::Validator numberAtLeast(double min);

}  // namespace eclair
