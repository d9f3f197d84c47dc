// decimal_number.h — the short decimal numbers of scene files ("-0.0378297", "1.5e-3") read
// exactly without std::from_chars, for the OBJ and NFF vertex lists.
#pragma once

#include <string_view>

namespace eclair {

// Reads the whole of `token` when it is a plain decimal ("-"? digits ["." digits] [e|E [+-] digits],
// at least one mantissa digit) of at most 19 significant digits, a mantissa of at most 2^53 and a
// power of ten within 10^+-22 (Clinger's fast path: one correctly rounded multiply or divide of
// two exact doubles, so the result is the one std::from_chars gives). Returns false, `value`
// untouched, for every other token: the caller then asks std::from_chars.
bool parseShortDecimal(std::string_view token, double& value);

}  // namespace eclair
