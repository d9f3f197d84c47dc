// display_transfer.h — how linear radiance becomes the values of an integer image file: scaled by
// the exposure (2^EV), then encoded with a transfer (sRGB, or linear for SPD's NFF convention,
// whose colours are already display values). Float formats store the exposed linear values.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include "scene/srgb.h"

namespace eclair {

enum class Transfer { Srgb, Linear };

inline const char* transferName(Transfer t) { return t == Transfer::Srgb ? "srgb" : "linear"; }

inline std::optional<Transfer> transferNamed(const std::string& name) {
    if (name == "srgb") return Transfer::Srgb;
    if (name == "linear") return Transfer::Linear;
    return std::nullopt;
}

// The factor an exposure of `ev` stops applies to linear values.
inline float exposureScale(double ev) { return static_cast<float>(std::exp2(ev)); }

// A linear value in [0, 1] to its encoding in [0, 1].
inline float encodeTransfer(float linear, Transfer t) {
    return t == Transfer::Srgb ? linearToSrgb(linear) : linear;
}

// An encoding in [0, 1] back to the linear value.
inline float decodeTransfer(float encoded, Transfer t) {
    return t == Transfer::Srgb ? srgbToLinear(encoded) : encoded;
}

}  // namespace eclair
