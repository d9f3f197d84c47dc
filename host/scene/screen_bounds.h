// screen_bounds.h — which pixels a camera ray can hit anything in: the scene's bounded primitives'
// box, its corners projected through the camera, as a rectangle of pixels. Outside it every
// camera ray misses (with no planes), so a renderer may treat those pixels as sky cheaply; the
// rectangle only guides such choices, never what a pixel shows.
#pragma once

#include "scene/aabb.h"
#include "scene/camera_basis.h"
#include "scene/pixel_window.h"
#include "scene/scene.h"

namespace eclair {

// The pixels whose film square a camera ray through some point of `box` may cross, one pixel more
// on every side (for rounding), clipped to the image; the whole image where part of the box is
// not in front of the eye, an empty window for an empty box.
PixelWindow projectedPixels(const Aabb& box, const CameraBasis& camera, const Vec3& eye);

// projectedPixels of every bounded primitive's box; the whole image when the scene has a plane.
PixelWindow coveredPixels(const Scene& scene);

// Pixels of `a` that are also in `b`.
long long overlapPixels(const PixelWindow& a, const PixelWindow& b);

}  // namespace eclair
