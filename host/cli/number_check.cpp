#include "cli/number_check.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>

namespace eclair {
namespace {

std::string shown(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

// "expected <what>, got '<text>'".
std::string refusal(const std::string& what, const std::string& text) { return "expected " + what + ", got '" + text + "'"; }

// from_chars takes no '+'; a sign must be followed by the number itself.
std::string_view withoutPlus(std::string_view text) {
    return text.size() > 1 && text[0] == '+' && text[1] != '-' ? text.substr(1) : text;
}

}  // namespace

std::optional<long long> wholeInteger(std::string_view text) {
    text = withoutPlus(text);
    long long value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

std::vector<std::string_view> splitFields(std::string_view text, char separator) {
    std::vector<std::string_view> fields;
    for (std::size_t start = 0;;) {
        const std::size_t end = std::min(text.find(separator, start), text.size());
        fields.push_back(text.substr(start, end - start));
        if (end == text.size()) return fields;
        start = end + 1;
    }
}

std::optional<double> wholeNumber(std::string_view text) {
    text = withoutPlus(text);
    // from_chars reads "nan" and "inf"; only digits, a point, signs and an exponent make a number here.
    for (char c : text) {
        if (!(c >= '0' && c <= '9') && c != '.' && c != '-' && c != '+' && c != 'e' && c != 'E') return std::nullopt;
    }
    double value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

CLI::Validator integerIn(long long min, long long max) {
    const std::string what = "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const std::optional<long long> value = wholeInteger(text);
            return value && *value >= min && *value <= max ? "" : refusal(what, text);
        },
        "");
}

CLI::Validator integerOf(std::vector<long long> allowed) {
    std::string what;
    for (std::size_t i = 0; i < allowed.size(); ++i) {
        what += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + std::to_string(allowed[i]);
    }
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const std::optional<long long> value = wholeInteger(text);
            for (long long a : allowed) {
                if (value == a) return "";
            }
            return refusal(what, text);
        },
        "");
}

CLI::Validator powerOfTwoIn(long long min, long long max) {
    const std::string what = "a power of 2 in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const std::optional<long long> value = wholeInteger(text);
            const bool power = value && *value > 0 && (*value & (*value - 1)) == 0;
            return power && *value >= min && *value <= max ? "" : refusal(what, text);
        },
        "");
}

CLI::Validator numberIn(double min, double max, bool minExcluded) {
    const std::string what = "a number in " + std::string(minExcluded ? "(" : "[") + shown(min) + ", " + shown(max) + "]";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const std::optional<double> value = wholeNumber(text);
            const bool above = value && (minExcluded ? *value > min : *value >= min);
            return above && *value <= max ? "" : refusal(what, text);
        },
        "");
}

CLI::Validator numberAtLeast(double min) {
    const std::string what = "a finite number >= " + shown(min);
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            const std::optional<double> value = wholeNumber(text);
            return value && *value >= min ? "" : refusal(what, text);
        },
        "");
}

}  // namespace eclair
