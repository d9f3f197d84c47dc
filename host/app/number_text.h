// number_text.h — a double as the app's text outputs print it (six significant digits, "%.6g").
#pragma once

#include <cstdio>
#include <string>

namespace eclair {

inline std::string numberText(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

}  // namespace eclair
