// pixel_window.h — a rectangle of an image's pixels, [x0, x1) × [y0, y1): the piece of the full
// image a crop (--crop) or a farm tile (--tile K/N) renders, and the halo adaptive refinement
// needs around it to make the same decisions as the full render.
#pragma once

#include <string>

#include "scene/antialiasing.h"

namespace eclair {

struct PixelWindow {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open bounds in the full image's pixels

    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    bool operator==(const PixelWindow&) const = default;
};

// The whole image.
PixelWindow wholeImage(int width, int height);
bool isWholeImage(const PixelWindow& w, int width, int height);

// "x0,y0,x1,y1" checked against a width × height image: integers, x0 < x1 <= width,
// y0 < y1 <= height. Throws SceneError naming `flag` and the problem.
PixelWindow parseCropWindow(const std::string& text, int width, int height, const std::string& flag = "--crop");

// Piece k (1-based) of n of a width × height image: row bands, band k holding rows
// [floor((k-1) H / n), floor(k H / n)). Throws SceneError naming `flag` unless 1 <= k <= n <= height.
PixelWindow tilePieceWindow(int k, int n, int width, int height, const std::string& flag = "--tile");

// "x0,y0,x1,y1" (what parseCropWindow reads).
std::string formatWindow(const PixelWindow& w);

// `w` grown by `margin` pixels on every side, clipped to the image.
PixelWindow grownWindow(const PixelWindow& w, int margin, int width, int height);

// Pixels around a window whose adaptive decisions reach into it (0 unless adaptive): a pixel's
// listing for level k depends on pixels up to k away (each detection reads the 8 neighbours and
// their listings), so a region grown by the number of levels, with pixels outside it treated as
// outside the image, refines every pixel of the window as the full render does; with dense
// blocks, kDenseBlock more, so that every block those pixels lie in is counted whole.
int adaptiveHalo(const Antialiasing& aa);

}  // namespace eclair
