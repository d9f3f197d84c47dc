#include "scene/polygon_triangulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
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

// A uniform grid over the polygon's bounds holding the corners that are not strictly convex:
// only those can lie inside an ear of a simple polygon, and an ear test looks only in the cells
// its triangle's bounds overlap, so most tests cost O(1) instead of O(n).
class ConcaveCornerGrid {
public:
    ConcaveCornerGrid(const std::vector<Point2>& points, std::size_t expected) {
        for (const Point2& p : points) {
            lo_ = {std::min(lo_.x, p.x), std::min(lo_.y, p.y)};
            hi_ = {std::max(hi_.x, p.x), std::max(hi_.y, p.y)};
        }
        side_ = std::max<std::size_t>(1, std::size_t(std::sqrt(double(expected))));
        cells_.resize(side_ * side_);
    }

    void insert(std::uint32_t i, const Point2& p) {
        cells_[cell(column(p.x, lo_.x, hi_.x), column(p.y, lo_.y, hi_.y))].push_back(i);
        every_.push_back(i);
    }

    // Calls visit(i) for every corner inserted in a cell that the box [a, b] overlaps (or for
    // every corner, when that is fewer than the cells), until visit returns false; returns
    // whether it never did.
    template <typename Visit>
    bool all(const Point2& a, const Point2& b, Visit&& visit) const {
        const std::size_t x0 = column(a.x, lo_.x, hi_.x), x1 = column(b.x, lo_.x, hi_.x);
        const std::size_t y0 = column(a.y, lo_.y, hi_.y), y1 = column(b.y, lo_.y, hi_.y);
        if ((x1 - x0 + 1) * (y1 - y0 + 1) >= every_.size()) return std::all_of(every_.begin(), every_.end(), visit);
        for (std::size_t y = y0; y <= y1; ++y) {
            for (std::size_t x = x0; x <= x1; ++x) {
                for (const std::uint32_t i : cells_[cell(x, y)]) {
                    if (!visit(i)) return false;
                }
            }
        }
        return true;
    }

    // Keeps in the flat list only the corners `keep` accepts; calls dropped(i) for the others (they
    // stay in their cells, where visitors skip them).
    template <typename Keep, typename Dropped>
    void prune(Keep&& keep, Dropped&& dropped) {
        std::erase_if(every_, [&](std::uint32_t i) {
            if (keep(i)) return false;
            dropped(i);
            return true;
        });
    }
    std::size_t size() const { return every_.size(); }

private:
    // The grid column (or row) of v in [lo, hi]; extents too large for a double go to the ends.
    std::size_t column(double v, double lo, double hi) const {
        const double t = (v - lo) / (hi - lo) * double(side_);
        if (!(t > 0.0)) return 0;
        return t >= double(side_ - 1) ? side_ - 1 : std::size_t(t);
    }
    std::size_t cell(std::size_t x, std::size_t y) const { return y * side_ + x; }

    Point2 lo_{INFINITY, INFINITY}, hi_{-INFINITY, -INFINITY};
    std::size_t side_ = 1;
    std::vector<std::vector<std::uint32_t>> cells_;
    std::vector<std::uint32_t> every_;
};

// The polygon's remaining vertices as a doubly linked ring, clipped ear by ear.
class EarClipper {
public:
    explicit EarClipper(std::vector<Point2> points)
        : p_(std::move(points)), n_(p_.size()), prev_(n_), next_(n_), alive_(n_, true), listed_(n_, false),
          concave_(p_, n_ / 2) {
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
            std::priority_queue<std::tuple<double, std::uint32_t>> heap;
            for (std::uint32_t i = here, k = 0; k < remaining; ++k, i = next_[i]) heap.push({corner(i), i});
            while (remaining > 3) {
                auto [area, i] = heap.top();
                heap.pop();
                if (!alive_[i] || area != corner(i)) continue;  // stale entry
                const std::uint32_t a = prev_[i], b = next_[i];
                here = remove(i, true);
                --remaining;
                heap.push({corner(a), a});
                heap.push({corner(b), b});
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
            concave_.insert(i, p_[i]);
        }
    }

    bool isEar(std::uint32_t i) const {
        const std::uint32_t a = prev_[i], c = next_[i];
        const Point2 &pa = p_[a], &pb = p_[i], &pc = p_[c];
        const Point2 lo{std::min({pa.x, pb.x, pc.x}), std::min({pa.y, pb.y, pc.y})};
        const Point2 hi{std::max({pa.x, pb.x, pc.x}), std::max({pa.y, pb.y, pc.y})};
        return concave_.all(lo, hi, [&](std::uint32_t k) {
            if (!alive_[k] || k == a || k == i || k == c || corner(k) > 0.0) return true;
            const Point2& q = p_[k];
            if (samePoint(q, pa) || samePoint(q, pb) || samePoint(q, pc)) return true;
            return !insideOrOn(q, pa, pb, pc);
        });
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
        // Corners turn convex as ears go: drop them from the flat list now and then (amortised
        // O(1) a clip).
        if (++removedSincePrune_ >= std::max<std::size_t>(64, concave_.size() / 2)) {
            removedSincePrune_ = 0;
            concave_.prune([&](std::uint32_t k) { return alive_[k] && corner(k) <= 0.0; },
                           [&](std::uint32_t k) { listed_[k] = false; });
        }
        return c;
    }

    std::vector<Point2> p_;
    std::size_t n_;
    std::vector<std::uint32_t> prev_, next_;
    std::vector<bool> alive_, listed_;  // listed_: in concave_ (entries are never taken out)
    ConcaveCornerGrid concave_;
    std::size_t removedSincePrune_ = 0;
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
