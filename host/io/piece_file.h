// piece_file.h — the files of a farm render's pieces (--crop, --tile K/N): the pixels with their
// position and provenance metadata (scene/piece_position.h). EXR float holds both exactly; PFM
// holds the floats and the metadata goes beside it (metadata_sidecar.h); PNG keeps the metadata
// in text chunks but quantises, so merge refuses it.
#pragma once

#include <string>

#include "scene/image.h"
#include "scene/image_file.h"

namespace eclair {

// Writes `image` with `metadata` to `path` by its extension (EXR as float), atomically.
void writePiece(const std::string& path, const Image& image, const ImageMetadata& metadata);

struct PieceImage {
    Image image;
    ImageMetadata metadata;
    std::string metadataSource;  // the file the metadata came from (the piece, or its sidecar)
};

// An exact piece: a float EXR, or a PFM with its sidecar. Throws SceneError naming the file for
// a PNG, a half-float EXR, or what cannot be read.
PieceImage readPiece(const std::string& path);

}  // namespace eclair
