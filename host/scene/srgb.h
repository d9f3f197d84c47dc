// srgb.h — the IEC 61966-2-1 sRGB transfer, the one C++ definition (the shaders have theirs in
// shaders/srgb.glsl): float for images, double for the CPU reference's adaptive sampling and the
// antialiasing report; and its inverse, for reading sRGB files back.
#pragma once

#include <cmath>

namespace eclair {

// A linear value in [0, 1] to its sRGB encoding in [0, 1].
inline float linearToSrgb(float linear) {
    if (linear <= 0.0031308f) return 12.92f * linear;
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

inline double linearToSrgb(double linear) {
    if (linear <= 0.0031308) return 12.92 * linear;
    return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

// An sRGB encoding in [0, 1] back to its linear value.
inline float srgbToLinear(float encoded) {
    if (encoded <= 0.04045f) return encoded / 12.92f;
    return std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

}  // namespace eclair
