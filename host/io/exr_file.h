// exr_file.h — OpenEXR through its C++ API: the beauty image as R, G, B; each ImageLayer as the
// EXR layer "name.R/G/B" (or "name.Y" for one channel); metadata as string attributes. Lossless
// ZIP compression, half or float pixels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/image_encoding.h"
#include "io/stored_image.h"
#include "scene/image_file.h"

namespace eclair {

// Throws SceneError naming `path` for a metadata key that is one of EXR's own header attributes.
std::vector<std::uint8_t> encodeExr(const ImageFile& file, ExrPixels pixels, const std::string& path);

// Reads R, G, B (or Y, as grey) as the beauty image, layers with R, G, B or Y channels, and string
// attributes as metadata (in name order: EXR keeps no other). Throws SceneError naming `sourceName`.
StoredImage decodeExr(const std::vector<std::uint8_t>& bytes, const std::string& sourceName);

}  // namespace eclair
