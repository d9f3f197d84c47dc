#include "io/decimal_number.h"

#include <array>
#include <cstdint>

namespace eclair {
namespace {

// 10^0 .. 10^22: every one a double exactly (5^22 < 2^53).
constexpr std::array<double, 23> kExactPowersOfTen{1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                   1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                   1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kMaxExactMantissa = std::uint64_t(1) << 53;
constexpr int kMaxSignificantDigits = 19;  // 10^19 - 1 < 2^64: no overflow while accumulating

bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

bool parseShortDecimal(std::string_view token, double& value) {
    const char* p = token.data();
    const char* const end = p + token.size();
    const bool negative = p != end && *p == '-';
    if (negative) ++p;
    std::uint64_t mantissa = 0;
    int significant = 0, fractionDigits = 0, mantissaDigits = 0;
    const auto digit = [&](char c) {
        ++mantissaDigits;
        if (mantissa == 0 && c == '0') return;  // leading zeros are not significant
        mantissa = mantissa * 10 + std::uint64_t(c - '0');
        ++significant;
    };
    for (; p != end && isDigit(*p) && significant <= kMaxSignificantDigits; ++p) digit(*p);
    if (p != end && *p == '.') {
        for (++p; p != end && isDigit(*p) && significant <= kMaxSignificantDigits; ++p) {
            digit(*p);
            ++fractionDigits;
        }
    }
    if (mantissaDigits == 0 || significant > kMaxSignificantDigits) return false;
    int exponent = 0;
    if (p != end && (*p == 'e' || *p == 'E')) {
        ++p;
        const bool negativeExponent = p != end && *p == '-';
        if (p != end && (*p == '-' || *p == '+')) ++p;
        if (p == end) return false;
        for (; p != end && isDigit(*p); ++p) {
            exponent = exponent * 10 + (*p - '0');
            if (exponent > 1000) return false;
        }
        if (negativeExponent) exponent = -exponent;
    }
    if (p != end || mantissa > kMaxExactMantissa) return false;
    exponent -= fractionDigits;
    if (exponent < -22 || exponent > 22) return false;
    const double m = double(mantissa);
    const double magnitude = exponent >= 0 ? m * kExactPowersOfTen[std::size_t(exponent)]
                                           : m / kExactPowersOfTen[std::size_t(-exponent)];
    value = negative ? -magnitude : magnitude;
    return true;
}

}  // namespace eclair
