// image_io.h — writing images by extension (.png: clamp, sRGB, 8-bit; .pfm: linear float32) and
// reading PFM back. Files are written to a temporary name in the same folder and renamed into
// place, so a failed or interrupted write (SIGINT, SIGTERM) never leaves a partial file.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scene/image.h"
#include "scene/srgb.h"

namespace eclair {

enum class ImageFormat { Png, Pfm };

// The format for a path's extension (case-insensitive); throws SceneError for any other.
ImageFormat imageFormatFor(const std::string& path);

void writeImage(const std::string& path, const Image& image);

// Clamp to [0, 1], sRGB-encode and quantise to 8 bits; NaN becomes 0.
std::uint8_t encodeSrgb8(float linear);

std::vector<std::uint8_t> encodePfm(const Image& image);
Image decodePfm(const std::vector<std::uint8_t>& bytes, const std::string& sourceName);
Image readPfm(const std::string& path);

// Writes `bytes` to `path` atomically (a hidden temporary file in the same folder, then rename).
// SIGINT or SIGTERM during the write removes the temporary file, then ends the process as the
// signal would have. `midWrite` (for tests) runs once half the bytes are in the temporary file.
void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes,
                         const std::function<void()>& midWrite = {});

}  // namespace eclair
