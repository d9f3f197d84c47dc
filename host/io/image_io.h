// image_io.h — writing image files by extension (.png: 8 or 16 bit, sRGB or linear, with text
// metadata; .exr: half or float with metadata and layers; .hdr: Radiance RGBE; .pfm: linear
// float32; .hdr and .pfm hold no metadata) and
// reading PFM back. Files are written to a temporary name in the same folder and renamed into
// place, so a failed or interrupted write (SIGINT, SIGTERM) never leaves a partial file.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "io/image_encoding.h"
#include "scene/image.h"
#include "scene/image_file.h"
#include "scene/srgb.h"

namespace eclair {

enum class ImageFormat { Png, Pfm, Exr, Hdr };

// The format for a path's extension (case-insensitive); throws SceneError for any other.
ImageFormat imageFormatFor(const std::string& path);

// "png", "pfm", "exr", "hdr".
const char* imageFormatName(ImageFormat format);

// Writes `file` to `path` in the format of its extension: the beauty image multiplied by
// 2^exposure, then (PNG) encoded with the transfer and bit depth. EXR holds the layers; for PNG,
// HDR and PFM each layer goes to a file of its own beside it, "out.<layer>.png", written before
// the beauty file (a one-channel layer as grey). HDR and PFM hold no metadata. Throws SceneError naming the
// file, or the layer or metadata key, that cannot be written.
void writeImageFile(const std::string& path, const ImageFile& file, const ImageEncoding& encoding);

// The path of layer `layer`'s own file beside `path`: "dir/out.png" -> "dir/out.depth.png".
std::string layerFilePath(const std::string& path, const std::string& layer);

// writeImageFile with no layers or metadata and the default encoding (8-bit sRGB PNG).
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
