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
constexpr std::ptrdiff_t kMaxMantissaDigits = 19;  // 10^19 - 1 < 2^64: no overflow accumulating
constexpr int kMaxExponentDigitsValue = 1000;      // beyond any fast-path exponent

bool isDigit(char c) { return static_cast<unsigned char>(c - '0') < 10; }

// Reads digits from `p` into `m` (wrapping past 19 digits, which the caller refuses); returns
// the first non-digit. One pass: the scan and the sum are the same loop.
const char* readDigits(const char* p, const char* last, std::uint64_t& m) {
    for (; p != last && isDigit(*p); ++p) m = m * 10 + std::uint64_t(*p - '0');
    return p;
}

}  // namespace

const char* readShortDecimal(const char* first, const char* last, double& value) {
    const char* p = first;
    const bool negative = p != last && *p == '-';
    if (negative) ++p;
    std::uint64_t mantissa = 0;
    const char* const integerBegin = p;
    const char* const integerEnd = p = readDigits(p, last, mantissa);
    const char* fractionBegin = p;
    if (p != last && *p == '.') fractionBegin = ++p;
    const char* const fractionEnd = p = readDigits(p, last, mantissa);
    const std::ptrdiff_t digits = (integerEnd - integerBegin) + (fractionEnd - fractionBegin);
    if (digits == 0 || digits > kMaxMantissaDigits) return nullptr;
    int exponent = 0;
    if (p != last && (*p == 'e' || *p == 'E')) {
        ++p;
        const bool negativeExponent = p != last && *p == '-';
        if (p != last && (*p == '-' || *p == '+')) ++p;
        if (p == last || !isDigit(*p)) return nullptr;
        for (; p != last && isDigit(*p); ++p) {
            exponent = exponent * 10 + (*p - '0');
            if (exponent > kMaxExponentDigitsValue) return nullptr;
        }
        if (negativeExponent) exponent = -exponent;
    }
    if (mantissa > kMaxExactMantissa) return nullptr;
    exponent -= static_cast<int>(fractionEnd - fractionBegin);
    if (exponent < -22 || exponent > 22) return nullptr;
    const double m = double(mantissa);
    const double magnitude = exponent >= 0 ? m * kExactPowersOfTen[std::size_t(exponent)]
                                           : m / kExactPowersOfTen[std::size_t(-exponent)];
    value = negative ? -magnitude : magnitude;
    return p;
}

bool parseShortDecimal(std::string_view token, double& value) {
    const char* const last = token.data() + token.size();
    double read = 0.0;
    if (readShortDecimal(token.data(), last, read) != last) return false;
    value = read;
    return true;
}

}  // namespace eclair
