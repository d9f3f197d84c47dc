// hdr_file.h — Radiance RGBE (.hdr) through stb: linear RGB with one shared 8-bit exponent per
// pixel (about 1% precision), no metadata and no layers. RGBE holds no negative values: negative
// and non-finite values are written as 0.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/stored_image.h"
#include "scene/image.h"

namespace eclair {

std::vector<std::uint8_t> encodeHdr(const Image& image, const std::string& path);

// Throws SceneError naming `sourceName` for a file that is not a readable Radiance image.
StoredImage decodeHdr(const std::vector<std::uint8_t>& bytes, const std::string& sourceName);

}  // namespace eclair
