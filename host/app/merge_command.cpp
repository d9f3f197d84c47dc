#include "app/merge_command.h"

#include <cstdint>
#include <iostream>

#include "io/image_io.h"
#include "io/piece_file.h"
#include "scene/errors.h"
#include "scene/piece_position.h"

namespace eclair {
namespace {

struct Piece {
    std::string path;
    Image image;
    ImageMetadata metadata;
    PiecePosition position;
};

Piece pieceAt(const std::string& path) {
    PieceImage file = readPiece(path);
    Piece p{path, std::move(file.image), std::move(file.metadata), {}};
    p.position = piecePositionOf(p.metadata, file.metadataSource);
    const PixelWindow& w = p.position.window;
    if (p.image.width != w.width() || p.image.height != w.height()) {
        throw SceneError(path + ": " + std::to_string(p.image.width) + " x " + std::to_string(p.image.height) +
                         " pixels, but its window " + formatWindow(w) + " is " + std::to_string(w.width()) + " x " +
                         std::to_string(w.height()));
    }
    return p;
}

// Throws unless `p` has the first piece's value of `key`.
void checkSame(const Piece& first, const Piece& p, const char* key, const std::string& what) {
    const std::string a = first.metadata.get(key).value_or(""), b = p.metadata.get(key).value_or("");
    if (a != b) {
        throw SceneError(p.path + ": " + what + " '" + b + "' differs from " + first.path + "'s '" + a +
                         "': pieces of different renders");
    }
}

std::string pixelText(std::size_t index, int width) {
    return "(" + std::to_string(index % std::size_t(width)) + ", " + std::to_string(index / std::size_t(width)) + ")";
}

}  // namespace

Image mergePieces(const std::vector<std::string>& piecePaths) {
    if (piecePaths.empty()) throw SceneError("merge: no pieces given");
    std::vector<Piece> pieces;
    for (const std::string& path : piecePaths) pieces.push_back(pieceAt(path));
    const Piece& first = pieces.front();
    const int width = first.position.fullWidth, height = first.position.fullHeight;
    for (const Piece& p : pieces) {
        checkSame(first, p, kPieceFullSizeKey, "full size");
        checkSame(first, p, kPieceSceneHashKey, "scene fingerprint (of " + p.metadata.get(kPieceSceneKey).value_or("?") + ")");
        checkSame(first, p, kPieceSettingsKey, "settings");
    }
    Image full(width, height);
    std::vector<int> owner(full.pixels.size(), -1);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const PixelWindow& w = pieces[i].position.window;
        std::uint64_t overlap = 0;
        std::size_t firstOverlap = 0;
        int other = -1;
        for (int y = w.y0; y < w.y1; ++y) {
            for (int x = w.x0; x < w.x1; ++x) {
                const std::size_t index = std::size_t(y) * std::size_t(width) + std::size_t(x);
                if (owner[index] >= 0) {
                    if (overlap++ == 0) {
                        firstOverlap = index;
                        other = owner[index];
                    }
                    continue;
                }
                owner[index] = int(i);
                full.pixels[index] = pieces[i].image.at(x - w.x0, y - w.y0);
            }
        }
        if (overlap != 0) {
            throw SceneError(pieces[std::size_t(other)].path + " and " + pieces[i].path + " overlap: " +
                             std::to_string(overlap) + " pixel(s) of " + pieces[i].path + " already covered, first at " +
                             pixelText(firstOverlap, width));
        }
    }
    std::uint64_t missing = 0;
    std::size_t firstMissing = 0;
    for (std::size_t index = 0; index < owner.size(); ++index) {
        if (owner[index] < 0 && missing++ == 0) firstMissing = index;
    }
    if (missing != 0) {
        std::string names;
        for (const Piece& p : pieces) names += (names.empty() ? "" : ", ") + p.path;
        throw SceneError("the pieces " + names + " leave " + std::to_string(missing) + " of the " +
                         std::to_string(width) + " x " + std::to_string(height) + " image's pixels uncovered, first at " +
                         pixelText(firstMissing, width));
    }
    return full;
}

int runMerge(const MergeOptions& options) {
    imageFormatFor(options.outputPath);  // reject an unsupported extension before reading
    const Image full = mergePieces(options.piecePaths);
    if (imageFormatFor(options.outputPath) == ImageFormat::Exr) {
        writeImageFile(options.outputPath, ImageFile{.beauty = full, .layers = {}, .metadata = {}},
                       ImageEncoding{.exrPixels = ExrPixels::Float});  // as exact as the pieces
    } else {
        writeImage(options.outputPath, full);
    }
    return 0;
}

}  // namespace eclair
