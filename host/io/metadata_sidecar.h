// metadata_sidecar.h — an image file's metadata beside it as JSON (IMAGE + ".json": one object of
// string values), for formats that carry none (PFM): the pieces of a farm render record their
// position there.
#pragma once

#include <string>

#include "scene/image_file.h"

namespace eclair {

std::string metadataSidecarPath(const std::string& imagePath);

// The JSON text of `metadata` (one object, keys in order), and back: throws SceneError naming
// `sourceName` for text that is not a JSON object of strings.
std::string metadataJson(const ImageMetadata& metadata);
ImageMetadata parseMetadataJson(const std::string& text, const std::string& sourceName);

// Written atomically (writeFileAtomically).
void writeMetadataSidecar(const std::string& imagePath, const ImageMetadata& metadata);

// Throws SceneError naming the sidecar when it is missing, is not JSON or holds a non-string value.
ImageMetadata readMetadataSidecar(const std::string& imagePath);

}  // namespace eclair
