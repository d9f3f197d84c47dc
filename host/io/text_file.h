// text_file.h — reads a whole file for the scene readers, with errors that name it.
#pragma once

#include <string>
#include <string_view>

namespace eclair {

// The file's bytes. Throws SceneError "path: cannot open <what>: reason" or "path: read error".
std::string readTextFile(const std::string& path, const std::string& what);

// The whole of `token` as a decimal number (a leading '+' allowed; "nan" and "inf" parse, so
// callers check finiteness); false when any character is left over.
bool parseNumber(std::string_view token, double& value);

// `value` as a short message would show it: %g, 6 significant digits ("1e+06", "0.5").
std::string formatNumber(double value);

}  // namespace eclair
