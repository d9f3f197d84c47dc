#include "scene/polygon_triangulation.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include <glm/geometric.hpp>

namespace eclair {
namespace {

struct Point2 {
    double x, y;
};

// Twice the signed area of (a, b, c): positive when counter-clockwise.
double orient(const Point2& a, const Point2& b, const Point2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// p inside or on the boundary of the counter-clockwise triangle (a, b, c).
bool insideOrOn(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
    return orient(a, b, p) >= 0.0 && orient(b, c, p) >= 0.0 && orient(c, a, p) >= 0.0;
}

}  // namespace

Vec3 newellNormal(std::span<const Vec3> polygon) {
    Vec3 n(0.0);
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec3& a = polygon[i];
        const Vec3& b = polygon[(i + 1) % polygon.size()];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

std::vector<TriangleIndices> triangulatePolygon(std::span<const Vec3> polygon) {
    std::vector<TriangleIndices> triangles;
    if (polygon.size() < 3) return triangles;
    const Vec3 normal = newellNormal(polygon);
    const Vec3 a = glm::abs(normal);
    if (!(std::max({a.x, a.y, a.z}) > 0.0)) return triangles;

    // Project onto the plane of the two axes other than the normal's dominant one, keeping the
    // polygon counter-clockwise in 2D.
    const int drop = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    const int u = (drop + 1) % 3, v = (drop + 2) % 3;
    const bool flip = normal[drop] < 0.0;
    std::vector<Point2> points;
    points.reserve(polygon.size());
    for (const Vec3& p : polygon) points.push_back({p[u], flip ? -p[v] : p[v]});

    if (polygon.size() == 3) {
        triangles.push_back({0, 1, 2});
        return triangles;
    }
    std::vector<std::uint32_t> ring(polygon.size());
    std::iota(ring.begin(), ring.end(), 0u);
    auto isEar = [&](std::size_t i) {
        const std::size_t n = ring.size();
        const Point2& prev = points[ring[(i + n - 1) % n]];
        const Point2& here = points[ring[i]];
        const Point2& next = points[ring[(i + 1) % n]];
        if (orient(prev, here, next) <= 0.0) return false;  // reflex or collinear corner
        for (std::size_t k = 0; k < n; ++k) {
            if (k == i || k == (i + 1) % n || k == (i + n - 1) % n) continue;
            const Point2& p = points[ring[k]];
            bool coincident = (p.x == prev.x && p.y == prev.y) || (p.x == here.x && p.y == here.y) ||
                              (p.x == next.x && p.y == next.y);
            if (!coincident && insideOrOn(p, prev, here, next)) return false;
        }
        return true;
    };
    auto clip = [&](std::size_t i, bool emit) {
        const std::size_t n = ring.size();
        if (emit) triangles.push_back({ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]});
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
    };
    while (ring.size() > 3) {
        bool clipped = false;
        for (std::size_t i = 0; i < ring.size(); ++i) {
            const std::size_t n = ring.size();
            const Point2& prev = points[ring[(i + n - 1) % n]];
            const Point2& next = points[ring[(i + 1) % n]];
            if (orient(prev, points[ring[i]], next) == 0.0) {  // collinear: drop the vertex
                clip(i, false);
                clipped = true;
                break;
            }
            if (isEar(i)) {
                clip(i, true);
                clipped = true;
                break;
            }
        }
        if (!clipped) {
            // Self-intersecting or numerically knotted: take the most convex corner.
            std::size_t best = 0;
            double bestArea = -std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < ring.size(); ++i) {
                const std::size_t n = ring.size();
                double area = orient(points[ring[(i + n - 1) % n]], points[ring[i]],
                                     points[ring[(i + 1) % n]]);
                if (area > bestArea) bestArea = area, best = i;
            }
            clip(best, true);
        }
    }
    if (orient(points[ring[0]], points[ring[1]], points[ring[2]]) != 0.0) {
        triangles.push_back({ring[0], ring[1], ring[2]});
    }
    return triangles;
}

}  // namespace eclair
