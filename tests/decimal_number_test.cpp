// decimal_number_test.cpp — the short-decimal reader gives the bits std::from_chars gives, takes
// no token from_chars would refuse, and leaves long, huge or odd tokens to from_chars.
#include <bit>
#include <charconv>
#include <cstdint>
#include <iostream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "io/decimal_number.h"
#include "io/text_file.h"

namespace eclair {
namespace {

// What parseNumber gave before the short path: a leading '+' skipped, then from_chars.
bool fromCharsNumber(std::string_view token, double& value) {
    const char* first = token.data();
    const char* last = first + token.size();
    if (first != last && *first == '+') ++first;
    auto [end, ec] = std::from_chars(first, last, value);
    return ec == std::errc() && end == last;
}

// "" when the short reader and parseNumber agree with from_chars on `token`, else what differs.
// Counts the tokens the short reader took in `taken`.
std::string disagreement(const std::string& token, int& taken) {
    double reference = 0.0;
    const bool referenceOk = fromCharsNumber(token, reference);
    double fast = 12345.0;
    if (parseShortDecimal(token, fast)) {
        ++taken;
        double exact = 0.0;
        auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), exact);
        if (ec != std::errc() || end != token.data() + token.size()) return "\"" + token + "\": from_chars refuses it";
        if (std::bit_cast<std::uint64_t>(fast) != std::bit_cast<std::uint64_t>(exact)) {
            char text[128];
            std::snprintf(text, sizeof text, "\"%s\": %.17g, from_chars %.17g", token.c_str(), fast, exact);
            return text;
        }
    } else if (fast != 12345.0) {
        return "\"" + token + "\": value written although not taken";
    }
    double viaParse = 0.0;
    const bool parseOk = parseNumber(token, viaParse);
    if (parseOk != referenceOk) return "\"" + token + "\": parseNumber " + (parseOk ? "accepts" : "refuses") + " it";
    if (parseOk && std::bit_cast<std::uint64_t>(viaParse) != std::bit_cast<std::uint64_t>(reference)) {
        return "\"" + token + "\": parseNumber differs from from_chars";
    }
    return "";
}

std::string randomDigits(std::mt19937& rng, int count) {
    std::string s;
    for (int i = 0; i < count; ++i) s += char('0' + rng() % 10);
    return s;
}

// A decimal of 0-12 integer and 0-12 fraction digits, maybe signed, maybe with an exponent; one
// in eight with a character replaced by one from the number alphabet.
std::string randomDecimal(std::mt19937& rng) {
    std::string s;
    const auto sign = rng() % 4;
    if (sign == 1) s += '-';
    if (sign == 2) s += '+';
    s += randomDigits(rng, int(rng() % 13));
    if (rng() % 4 != 0) s += '.' + randomDigits(rng, int(rng() % 13));
    if (rng() % 3 == 0) {
        s += rng() % 2 ? 'e' : 'E';
        const auto exponentSign = rng() % 3;
        if (exponentSign == 1) s += '-';
        if (exponentSign == 2) s += '+';
        s += randomDigits(rng, 1 + int(rng() % 3));
    }
    if (rng() % 8 == 0 && !s.empty()) {
        static const std::string alphabet = "0123456789.eE+-x";
        s[rng() % s.size()] = alphabet[rng() % alphabet.size()];
    }
    return s;
}

TEST(ShortDecimal, RoundsLikeFromCharsOnRandomDecimals) {
    const unsigned seed = 20261215;
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    int taken = 0;
    const int count = 200000;
    for (int i = 0; i < count; ++i) {
        const std::string token = randomDecimal(rng);
        const std::string problem = disagreement(token, taken);
        ASSERT_EQ(problem, "") << "seed " << seed << ", token " << i;
    }
    // Nearly half are short enough for the fast path: the comparison tests it, not only from_chars.
    EXPECT_GT(taken, count / 3) << "seed " << seed;
}

TEST(ShortDecimal, RoundsLikeFromCharsOnHardDecimals) {
    int taken = 0;
    for (const char* token : {
             "0", "-0", "0.0", "-0.0", "0e5", "1", "-1", "1.", ".5", "-.5", "1.e3", "00000001.5000000", "3.69692",
             "0.242808", "-5.24899", "0.1", "0.2", "0.3", "1e22", "1e-22", "9007199254740992", "9007199254740993",
             "-9007199254740992e-22", "9007199254740991e22", "1e23", "1e-23", "123456789012345678", "1234567890123456789",
             "12345678901234567890", "0.000000000000000000001", "0.0000000000000000000001", "4.9406564584124654e-324",
             "1.7976931348623157e308", "1e309", "2.2250738585072014e-308", "0.30000000000000004", "1.0000000000000002",
             "5e-324", "1e400", "1e-400", "1E5", "1e+5", "1e-5", "1e05", "1e0000000000000000001", "7.038531e-26",
             "4503599627370496.5", "4503599627370497.5", "2.5", "0.5e1", "45035996.273704985", "+1.5", "+-1", "--1",
             "-", "+", ".", "-.", "e5", "1e", "1e+", "1e-", "1ee5", "1.5.2", "1..2", "nan", "inf", "-inf", "0x10", "1x",
             " 1", "1 ", ""}) {
        EXPECT_EQ(disagreement(token, taken), "");
    }
    EXPECT_GT(taken, 20);
}

TEST(ShortDecimal, LeavesLongHugeAndOddTokensToFromChars) {
    for (const char* token : {"9007199254740993", "12345678901234567890", "1e23", "1e-23", "0.00000000000000000000001",
                              "1e309", "nan", "inf", "0x10", "", "-", ".", "1e", "1e+", "+1", "1 "}) {
        double value = 7.0;
        EXPECT_FALSE(parseShortDecimal(token, value)) << token;
        EXPECT_EQ(value, 7.0) << token;
    }
    double value = 0.0;
    EXPECT_TRUE(parseShortDecimal("-0.0378297", value));
    EXPECT_EQ(value, -0.0378297);
}

}  // namespace
}  // namespace eclair
