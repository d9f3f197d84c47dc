#include "scene/thin_features.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "scene/camera_basis.h"

namespace eclair {
namespace {

constexpr double kHalfDiagonal = 0.70710678118654757;  // of a pixel, in pixels

// A point's film position in pixels, its depth along the view (<= 0 behind the eye) and 1 / cos
// of its angle to the view axis.
struct FilmPoint {
    double x = 0.0, y = 0.0, depth = 0.0, secant = 1.0;
};

class Film {
public:
    explicit Film(const Scene& scene)
        : camera_(cameraBasis(scene.camera, scene.width, scene.height)), eye_(scene.camera.from),
          pixelsPerUnit_(0.5 * double(scene.height) / camera_.tanHalfFov) {}

    // CameraBasis::film of the point, and its secant |d| / depth.
    FilmPoint project(const Vec3& p) const {
        const Vec3 d = p - eye_;
        const CameraBasis::FilmPoint f = camera_.film(d);
        return {f.x, f.y, f.depth, f.depth > 0.0 ? glm::length(d) / f.depth : 1.0};
    }

    // The film radius, in pixels, of a ball of radius r centred at depth z and angle theta off
    // the view axis (secant = 1 / cos theta), bounded: its silhouette's half angle is
    // asin(r / distance), under r / (z - r) as the distance is at least z; the film stretches
    // it by 1 / cos theta across (tangentially) and 1 / cos^2 theta along the radius, where the
    // distance is z / cos theta: r / (z - r) / cos theta in all.
    double radius(double r, double z, double secant) const {
        return z > r ? pixelsPerUnit_ * r / (z - r) * secant : INFINITY;
    }

private:
    CameraBasis camera_;
    Vec3 eye_;
    double pixelsPerUnit_;  // at depth 1
};

// The x interval of points (x, cy) within `reach` of the segment a-b, or an empty one (lo > hi).
struct Interval {
    double lo = INFINITY, hi = -INFINITY;
    void grow(double l, double h) {
        if (l <= h) lo = std::min(lo, l), hi = std::max(hi, h);
    }
};

Interval rowOfCapsule(double ax, double ay, double bx, double by, double reach, double cy) {
    Interval out;
    for (const auto& [px, py] : {std::pair{ax, ay}, std::pair{bx, by}}) {
        const double dy = cy - py;
        if (std::abs(dy) <= reach) {
            const double half = std::sqrt(reach * reach - dy * dy);
            out.grow(px - half, px + half);
        }
    }
    // The band between the end discs: points whose projection onto the segment's line falls
    // within it, at most `reach` from that line. Each condition is linear in x.
    const double dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
    if (length2 == 0.0) return out;
    const double length = std::sqrt(length2), ry = cy - ay;
    Interval band{-INFINITY, INFINITY};
    auto within = [&band](double slope, double offset, double low, double high) {
        // low <= slope * x + offset <= high
        if (slope == 0.0) {
            if (offset < low || offset > high) band = {};
            return;
        }
        double l = (low - offset) / slope, h = (high - offset) / slope;
        if (l > h) std::swap(l, h);
        band.lo = std::max(band.lo, l), band.hi = std::min(band.hi, h);
    };
    within(-dy, dx * ry + dy * ax, -reach * length, reach * length);  // dx ry - dy (x - ax)
    within(dx, -dx * ax + dy * ry, 0.0, length2);                   // (x - ax) dx + ry dy
    if (band.lo <= band.hi) out.grow(band.lo, band.hi);
    return out;
}

// Adds the pixels of `region` whose centres lie within `reach` of the film segment a-b.
void addCapsule(const FilmPoint& a, const FilmPoint& b, double reach, const PixelWindow& region,
                std::vector<PixelSpan>& spans) {
    const double top = std::min(a.y, b.y) - reach, bottom = std::max(a.y, b.y) + reach;
    const double limit = double(region.y1);
    const int y0 = std::max(region.y0, int(std::ceil(std::clamp(top - 0.5, -1.0, limit)))),
              y1 = std::min(region.y1, int(std::floor(std::clamp(bottom - 0.5, -1.0, limit))) + 1);
    for (int y = y0; y < y1; ++y) {
        const Interval row = rowOfCapsule(a.x, a.y, b.x, b.y, reach, double(y) + 0.5);
        if (!(row.lo <= row.hi)) continue;
        const double lo = std::clamp(std::ceil(row.lo - 0.5), double(region.x0), double(region.x1));
        const double hi = std::clamp(std::floor(row.hi - 0.5) + 1.0, double(region.x0), double(region.x1));
        if (lo < hi) spans.push_back({y, int(lo), int(hi)});
    }
}

// Spans sorted by row and column, with the gaps of `gap` pixels or fewer between spans of a row
// closed (their pixels listed too): 0 merges only overlapping and touching spans.
std::vector<PixelSpan> closedGaps(const std::vector<PixelSpan>& spans, int gap) {
    std::vector<PixelSpan> out;
    for (const PixelSpan& s : spans) {
        if (!out.empty() && out.back().y == s.y && s.x0 - out.back().x1 <= gap) {
            out.back().x1 = std::max(out.back().x1, s.x1);
        } else {
            out.push_back(s);
        }
    }
    return out;
}

// Sorted by row and column, overlapping and touching spans of a row merged.
std::vector<PixelSpan> merged(std::vector<PixelSpan> spans) {
    std::sort(spans.begin(), spans.end(), [](const PixelSpan& p, const PixelSpan& q) {
        return p.y != q.y ? p.y < q.y : p.x0 < q.x0;
    });
    return closedGaps(spans, 0);
}

// Calls visit(a, b, reach) for each thin primitive of the scene: its film segment a-b (a == b
// for a sphere) and the distance from it within which a pixel's centre is listed.
template <typename Visit>
void forEachThinPrimitive(const Scene& scene, int baseSpp, Visit&& visit) {
    if (baseSpp < 1) return;
    const Film film(scene);
    // Half the base samples' spacing (header).
    const double widest = 0.5 / std::sqrt(double(baseSpp));
    // Film positions far outside the image (or not finite, for coordinates near the double
    // range) are left out (header).
    const double bound = 4.0 * double(std::max(scene.width, scene.height)) + 1e6;
    auto visitIfThin = [&](const FilmPoint& a, const FilmPoint& b, double radius) {
        for (double v : {a.x, a.y, b.x, b.y}) {
            if (!(std::abs(v) < bound)) return;
        }
        if (2.0 * radius < widest) visit(a, b, radius + kHalfDiagonal);
    };
    for (const Cone& c : scene.cones) {
        const FilmPoint a = film.project(c.base), b = film.project(c.apex);
        if (!(a.depth > 0.0 && b.depth > 0.0)) continue;
        // Along the axis r(t) / (z(t) - r(t)) is a ratio of linear functions and the secant's
        // square 1 + |tangents|^2 is convex: each largest at an end.
        const double secant = std::max(a.secant, b.secant);
        visitIfThin(a, b, std::max(film.radius(c.baseRadius, a.depth, secant), film.radius(c.apexRadius, b.depth, secant)));
    }
    for (const Sphere& s : scene.spheres) {
        const FilmPoint centre = film.project(s.center);
        if (centre.depth > 0.0) visitIfThin(centre, centre, film.radius(s.radius, centre.depth, centre.secant));
    }
}

}  // namespace

std::vector<PixelSpan> thinFeaturePixels(const Scene& scene, const PixelWindow& region, int baseSpp) {
    std::vector<PixelSpan> spans;
    if (region.width() <= 0 || region.height() <= 0) return spans;
    // Spans are merged whenever they outnumber the region's pixels, so that a scene of millions
    // of tiny spheres holds at most about twice that many at a time.
    const std::size_t mergeAt = std::max<std::size_t>(1024, std::size_t(region.width()) * std::size_t(region.height()));
    forEachThinPrimitive(scene, baseSpp, [&](const FilmPoint& a, const FilmPoint& b, double reach) {
        addCapsule(a, b, reach, region, spans);
        if (spans.size() > mergeAt) spans = merged(std::move(spans));
    });
    spans = merged(std::move(spans));
    for (int gap = 1; spans.size() > kMaxThinFeatureSpans; gap *= 2) spans = closedGaps(spans, gap);
    return spans;
}

}  // namespace eclair
