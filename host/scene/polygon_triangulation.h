// polygon_triangulation.h — splits a planar polygon, convex or concave, into triangles by ear
// clipping (a fan from vertex 0 is wrong for concave polygons such as the SPD gears' 144-gons).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "scene/scene.h"

namespace eclair {

using TriangleIndices = std::array<std::uint32_t, 3>;

// The most vertices one polygon (an OBJ face, an NFF "p" or "pp") may have (docs/scene-format.md,
// "Limits"): ear clipping one that large takes milliseconds for ordinary polygons.
inline constexpr std::size_t kMaxPolygonVertices = 65536;

// Triangles over indices into `polygon`, each in the polygon's own winding order. Zero-area
// slivers from collinear vertices are dropped. Empty when the polygon has zero area (fewer than
// three vertices, all collinear, or coincident). Works in the plane of the polygon's Newell
// normal; a self-intersecting polygon still yields a covering set of triangles. Ear tests look
// only at reflex corners near the ear (a grid), so a 65536-vertex star takes milliseconds.
std::vector<TriangleIndices> triangulatePolygon(std::span<const Vec3> polygon);

// The Newell normal: area-weighted, not normalised; zero for a degenerate polygon.
Vec3 newellNormal(std::span<const Vec3> polygon);

}  // namespace eclair
