// camera_basis.h — the pinhole camera's frame in double, shared by the CPU reference, the
// Vulkan scene packer and the stability probes: w along the view, u to the right, v up (an
// orthonormal basis from Camera::up), and the rule that takes a film position to a ray direction.
// The shader builds its rays in float from the packed axes u * tanHalfFov * aspect, v * tanHalfFov
// and w.
#pragma once

#include "scene/scene.h"

namespace eclair {

struct CameraBasis {
    Vec3 u, v, w;
    double tanHalfFov = 0.0;  // tan(fov / 2): the film's half height at distance 1
    double aspect = 1.0;      // width / height
    double width = 1.0, height = 1.0;  // the image, in pixels

    // The unit direction through film position (fx, fy), in pixels from the image's top-left
    // corner: w + tanHalfFov (sx u + sy v), sx = (2 fx / width - 1) aspect, sy = 1 - 2 fy / height.
    Vec3 direction(double fx, double fy) const;

    // The inverse: the film position (x, y, in pixels) of the ray from the eye along d, and d's
    // depth along w. x and y mean something only where depth > 0 (in front of the eye).
    struct FilmPoint {
        double x = 0.0, y = 0.0, depth = 0.0;
    };
    FilmPoint film(const Vec3& d) const;
};

CameraBasis cameraBasis(const Camera& camera, int width, int height);

}  // namespace eclair
