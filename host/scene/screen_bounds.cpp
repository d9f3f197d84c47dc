#include "scene/screen_bounds.h"

#include <algorithm>
#include <cmath>

namespace eclair {

PixelWindow projectedPixels(const Aabb& box, const CameraBasis& camera, const Vec3& eye) {
    const int width = int(camera.width), height = int(camera.height);
    if (box.empty()) return {};
    double fx0 = INFINITY, fx1 = -INFINITY, fy0 = INFINITY, fy1 = -INFINITY;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p{corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                     corner & 4 ? box.max.z : box.min.z};
        const CameraBasis::FilmPoint f = camera.film(p - eye);
        if (!(f.depth > 0.0)) return wholeImage(width, height);  // behind the eye or on its plane
        fx0 = std::min(fx0, f.x), fx1 = std::max(fx1, f.x);
        fy0 = std::min(fy0, f.y), fy1 = std::max(fy1, f.y);
    }
    if (!std::isfinite(fx0 + fx1 + fy0 + fy1)) return wholeImage(width, height);
    auto pixel = [](double f, int limit) { return int(std::clamp(std::floor(f), -2.0, double(limit) + 2.0)); };
    PixelWindow w{.x0 = std::max(0, pixel(fx0, width) - 1),
                  .y0 = std::max(0, pixel(fy0, height) - 1),
                  .x1 = std::min(width, pixel(fx1, width) + 2),
                  .y1 = std::min(height, pixel(fy1, height) + 2)};
    if (w.x0 >= w.x1 || w.y0 >= w.y1) return {};
    return w;
}

PixelWindow coveredPixels(const Scene& scene) {
    if (!scene.planes.empty()) return wholeImage(scene.width, scene.height);
    Aabb box;
    for (const Sphere& s : scene.spheres) box.grow(boundsOf(s));
    for (const Triangle& t : scene.triangles) box.grow(boundsOf(t));
    for (const Cone& c : scene.cones) box.grow(boundsOf(c));
    return projectedPixels(box, cameraBasis(scene.camera, scene.width, scene.height), scene.camera.from);
}

long long overlapPixels(const PixelWindow& a, const PixelWindow& b) {
    const long long w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
    const long long h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
    return w > 0 && h > 0 ? w * h : 0;
}

}  // namespace eclair
