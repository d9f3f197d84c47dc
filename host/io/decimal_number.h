// decimal_number.h — the short decimal numbers of scene files ("-0.0378297", "1.5e-3") read
// exactly without std::from_chars, for the OBJ and NFF vertex lists.
#pragma once

#include <string_view>

namespace eclair {

// Reads the plain decimal at `first` ("-"? digits ["." digits] [e|E [+-] digits], at least one
// mantissa digit, all of it before `last`) when it has at most 19 mantissa digits, a mantissa of
// at most 2^53 and a power of ten within 10^+-22 (Clinger's fast path: one correctly rounded
// multiply or divide of two exact doubles, so the result is the one std::from_chars gives).
// Returns the end of what it read, or nullptr (`value` untouched) when the text there is not
// such a number: the caller then asks std::from_chars. The end is where the number's grammar
// stops; the caller checks that what follows is a separator.
const char* readShortDecimal(const char* first, const char* last, double& value);

// readShortDecimal over the whole of `token`: false (`value` untouched) when it is not one.
bool parseShortDecimal(std::string_view token, double& value);

}  // namespace eclair
