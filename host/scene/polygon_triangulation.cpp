#include "scene/polygon_triangulation.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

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

bool samePoint(const Point2& p, const Point2& q) { return p.x == q.x && p.y == q.y; }

// The polygon's remaining vertices as a doubly linked ring, and the corners that are not strictly
// convex: only those can lie inside an ear of a simple polygon, so an ear test looks at them alone
// and costs O(concave) instead of O(n).
class EarClipper {
public:
    explicit EarClipper(std::vector<Point2> points) : p_(std::move(points)), n_(p_.size()), prev_(n_), next_(n_),
                                                      alive_(n_, true), listed_(n_, false) {
        for (std::size_t i = 0; i < n_; ++i) {
            prev_[i] = std::uint32_t((i + n_ - 1) % n_);
            next_[i] = std::uint32_t((i + 1) % n_);
        }
        for (std::uint32_t i = 0; i < n_; ++i) noteCorner(i);
    }

    std::vector<TriangleIndices> run() {
        std::size_t remaining = n_;
        std::uint32_t here = 0;
        std::size_t misses = 0;  // ear tests failed since the last clip
        while (remaining > 3 && misses <= remaining) {
            const double area = corner(here);
            if (area == 0.0) {  // collinear: drop the vertex, no sliver
                here = remove(here, false);
                --remaining;
                misses = 0;
            } else if (area > 0.0 && isEar(here)) {
                here = remove(here, true);
                --remaining;
                misses = 0;
            } else {
                here = next_[here];
                ++misses;
            }
        }
        // No ear in a whole turn: self-intersecting or numerically knotted. Clip the most convex
        // corner, repeatedly (a heap keeps this O(n log n)).
        if (remaining > 3) {
            for (std::uint32_t i = here, k = 0; k < remaining; ++k, i = next_[i]) heap_.push({corner(i), i});
            while (remaining > 3) {
                auto [area, i] = heap_.top();
                heap_.pop();
                if (!alive_[i] || area != corner(i)) continue;  // stale entry
                const std::uint32_t a = prev_[i], b = next_[i];
                here = remove(i, true);
                --remaining;
                heap_.push({corner(a), a});
                heap_.push({corner(b), b});
            }
        }
        if (remaining == 3) {
            const std::uint32_t a = here, b = next_[a], c = next_[b];
            if (orient(p_[a], p_[b], p_[c]) != 0.0) triangles_.push_back({a, b, c});
        }
        return std::move(triangles_);
    }

private:
    double corner(std::uint32_t i) const { return orient(p_[prev_[i]], p_[i], p_[next_[i]]); }

    void noteCorner(std::uint32_t i) {
        if (corner(i) <= 0.0 && !listed_[i]) {
            listed_[i] = true;
            concave_.push_back(i);
        }
    }

    bool isEar(std::uint32_t i) const {
        const std::uint32_t a = prev_[i], c = next_[i];
        const Point2 &pa = p_[a], &pb = p_[i], &pc = p_[c];
        for (const std::uint32_t k : concave_) {
            if (!alive_[k] || k == a || k == i || k == c || corner(k) > 0.0) continue;
            const Point2& q = p_[k];
            if (samePoint(q, pa) || samePoint(q, pb) || samePoint(q, pc)) continue;
            if (insideOrOn(q, pa, pb, pc)) return false;
        }
        return true;
    }

    // Unlinks i (emitting the triangle it closes when `emit`) and returns its successor.
    std::uint32_t remove(std::uint32_t i, bool emit) {
        const std::uint32_t a = prev_[i], c = next_[i];
        if (emit) triangles_.push_back({a, i, c});
        next_[a] = c;
        prev_[c] = a;
        alive_[i] = false;
        noteCorner(a);
        noteCorner(c);
        if (++removed_ % 64 == 0) compact();
        return c;
    }

    // Drops list entries for removed or now convex corners.
    void compact() {
        std::erase_if(concave_, [&](std::uint32_t k) {
            const bool stale = !alive_[k] || corner(k) > 0.0;
            if (stale) listed_[k] = false;
            return stale;
        });
    }

    std::vector<Point2> p_;
    std::size_t n_;
    std::vector<std::uint32_t> prev_, next_;
    std::vector<bool> alive_, listed_;
    std::vector<std::uint32_t> concave_;
    std::size_t removed_ = 0;
    std::priority_queue<std::tuple<double, std::uint32_t>> heap_;
    std::vector<TriangleIndices> triangles_;
};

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
    if (polygon.size() < 3) return {};
    const Vec3 normal = newellNormal(polygon);
    const Vec3 a = glm::abs(normal);
    if (!(std::max({a.x, a.y, a.z}) > 0.0)) return {};
    if (polygon.size() == 3) return {{0, 1, 2}};

    // Project onto the plane of the two axes other than the normal's dominant one, keeping the
    // polygon counter-clockwise in 2D.
    const int drop = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    const int u = (drop + 1) % 3, v = (drop + 2) % 3;
    const bool flip = normal[drop] < 0.0;
    std::vector<Point2> points;
    points.reserve(polygon.size());
    for (const Vec3& p : polygon) points.push_back({p[u], flip ? -p[v] : p[v]});
    return EarClipper(std::move(points)).run();
}

}  // namespace eclair
