// piece_position.h — where a rendered piece (--crop, --tile K/N) lies in the full image, kept in
// the piece file's metadata so that `eclair merge` can place it and check the pieces fit.
#pragma once

#include <string>

#include "scene/image_file.h"
#include "scene/pixel_window.h"

namespace eclair {

// Metadata keys of a piece file.
inline constexpr const char* kPieceFullSizeKey = "eclair.piece.full_size";  // "W,H"
inline constexpr const char* kPieceWindowKey = "eclair.piece.window";       // "x0,y0,x1,y1", half-open
inline constexpr const char* kPieceSceneKey = "eclair.scene";               // the scene path given
inline constexpr const char* kPieceSceneHashKey = "eclair.scene_hash";      // FNV-1a 64 of its bytes, hex
inline constexpr const char* kPieceSettingsKey = "eclair.settings";         // what changes the pixels

struct PiecePosition {
    int fullWidth = 0;
    int fullHeight = 0;
    PixelWindow window;
};

void setPiecePosition(ImageMetadata& metadata, const PiecePosition& position);

// The position `metadata` records; throws SceneError naming `file` and the key when a key is
// missing or malformed, or the window leaves the full image.
PiecePosition piecePositionOf(const ImageMetadata& metadata, const std::string& file);

// FNV-1a, 64 bits, as 16 lower-case hex digits: the scene's fingerprint in piece files.
std::string fnv1aHex(const std::string& bytes);

}  // namespace eclair
