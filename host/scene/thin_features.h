// thin_features.h — the pixels where a bounded primitive narrower than the adaptive base pass's
// sample spacing may show. Such a primitive (a pole or wire thinner than a pixel, a sphere smaller
// than one) can fall between all of a pixel's base samples, and then between those of its
// neighbours too, so detection, which compares samples, never sees it. Both backends list these
// pixels for refinement after the base pass as if their samples disagreed (docs/antialiasing.md,
// "Thin features"); their own samples then decide how far they go.
//
// A cone or sphere is thin when its projected diameter, at its widest, is below half the spacing
// of the base samples, 0.5 / sqrt(baseSpp) pixels: a pixel's base samples then hit it fewer than
// sqrt(baseSpp) / 2 times on average (0.71 for two), so runs of pixels that all miss it are
// likely to be longer than propagation, one pixel a level, can bridge. Wider ones propagation
// finds from the pixels that hit them (the thin poles at 256², where some of their poles and
// wires are 0.35-0.7 px wide: listing those too, with the whole spacing as the bound, cost 1 %
// more camera rays for an RMSE 1 % higher; docs/antialiasing.md, "Thin features"). Its pixels
// are those whose centre lies within its projected radius plus half a pixel's diagonal of its
// projected axis (a segment; a sphere's centre), so every pixel whose square its silhouette
// crosses is among them; the projected radius is bounded off the view axis too, where the film
// stretches a silhouette by 1 / cos of its angle to the axis. What the camera sees
// only in a mirror or through glass, triangles (a mesh's small triangles tile a surface), and
// primitives not wholly in front of the eye or reaching a million pixels off the image are not
// listed.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/pixel_window.h"
#include "scene/scene.h"

namespace eclair {

// Pixels [x0, x1) of row y.
struct PixelSpan {
    int y = 0, x0 = 0, x1 = 0;
    bool operator==(const PixelSpan&) const = default;
};

// The pixels of `region` that may show a thin primitive of the scene (at its image size, seen
// through its camera) for a base pass of `baseSpp` samples, as spans sorted by row, then column,
// none overlapping or touching another of its row. At most kMaxThinFeatureSpans spans (the
// Vulkan backend writes each with a command of its own): beyond that, the gaps between a row's
// spans are closed, the narrowest first (gaps of 1 pixel, then 2, 4, ...), their pixels listed
// too — a starfield of tiny spheres at 4K costs more samples, never a missed star. The region's
// rows are fewer than the bound (16,384 at most), so closing gaps always reaches it.
inline constexpr std::size_t kMaxThinFeatureSpans = 1u << 16;
std::vector<PixelSpan> thinFeaturePixels(const Scene& scene, const PixelWindow& region, int baseSpp);

}  // namespace eclair
