// image_reader.h — reading images back by extension: .png (any bit depth, grey or colour, alpha
// dropped; text chunks) through libpng, .exr (layers, string attributes) through OpenEXR, .hdr
// (Radiance RGBE) through stb_image, and .pfm through the PFM decoder. Each format is one entry of a table, so that readers of other formats
// are added by extension.
#pragma once

#include <string>
#include <vector>

#include "io/stored_image.h"
#include "scene/image_file.h"

namespace eclair {

// The values as stored, for `eclair compare`. Throws SceneError naming the file for an unknown
// extension, a file that cannot be read or one that does not decode.
StoredImage readStoredImage(const std::string& path);

// The file as linear radiance, with its layers and metadata where the format has them: PNG codes
// are decoded with the file's transfer (sRGB unless gAMA says 1.0); the exposure the writer
// applied stays in the values. Throws as readStoredImage.
ImageFile readImageFile(const std::string& path);

// The extensions the readers know: ".exr", ".hdr", ".pfm", ".png".
std::vector<std::string> readableImageExtensions();

}  // namespace eclair
