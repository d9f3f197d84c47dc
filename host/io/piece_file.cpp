#include "io/piece_file.h"

#include "io/image_io.h"
#include "io/image_reader.h"
#include "io/metadata_sidecar.h"
#include "scene/errors.h"

namespace eclair {

void writePiece(const std::string& path, const Image& image, const ImageMetadata& metadata) {
    if (imageFormatFor(path) == ImageFormat::Pfm) {
        writeImage(path, image);
        writeMetadataSidecar(path, metadata);
        return;
    }
    writeImageFile(path, ImageFile{.beauty = image, .layers = {}, .metadata = metadata},
                   ImageEncoding{.exrPixels = ExrPixels::Float});
}

PieceImage readPiece(const std::string& path) {
    const ImageFormat format = imageFormatFor(path);
    if (format == ImageFormat::Pfm) return {readPfm(path), readMetadataSidecar(path), metadataSidecarPath(path)};
    if (format != ImageFormat::Exr) {
        throw SceneError(path + ": a " + imageFormatName(format) +
                         " piece is quantised; merge reads exact pieces, .exr (float) or .pfm");
    }
    StoredImage stored = readStoredImage(path);
    if (stored.bitsPerChannel != 32) {
        throw SceneError(path + ": half-float EXR is not exact; merge reads float EXR or PFM pieces");
    }
    return {std::move(stored.file.beauty), std::move(stored.file.metadata), path};
}

}  // namespace eclair
