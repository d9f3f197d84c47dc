#include "scene/bvh_references.h"

#include <cmath>
#include <limits>

namespace eclair {
namespace {

double summedArea(const Cone& c, std::uint32_t pieces) {
    double area = 0.0;
    for (std::uint32_t i = 0; i < pieces; ++i) area += conePieceBounds(c, double(i) / pieces, double(i + 1) / pieces).area();
    return area;
}

std::uint32_t conePieces(const Cone& c, const ReferenceSplitting& s) {
    std::uint32_t pieces = 1;
    double area = summedArea(c, 1);
    while (pieces < s.maxPieces) {
        const double next = summedArea(c, pieces + 1);
        if (!(next <= (1.0 - s.minAreaGain) * area)) break;
        area = next;
        ++pieces;
    }
    return pieces;
}

}  // namespace

Aabb conePieceBounds(const Cone& c, double f0, double f1) {
    const Vec3 axis = c.apex - c.base;
    const double length = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    const Vec3 unit = axis / length;
    // The shader's axial distance of a hit rounds with the size of |hit - base| (at most the
    // length and the larger radius); 1e-4 of that is far above float32's few ulps.
    const double margin = 1e-4 * (length + std::max(c.baseRadius, c.apexRadius));
    const double h0 = std::max(0.0, f0 * length - (f0 > 0.0 ? margin : 0.0));
    const double h1 = std::min(length, f1 * length + (f1 < 1.0 ? margin : 0.0));
    const Vec3 reach{std::sqrt(std::max(0.0, 1.0 - unit.x * unit.x)), std::sqrt(std::max(0.0, 1.0 - unit.y * unit.y)),
                     std::sqrt(std::max(0.0, 1.0 - unit.z * unit.z))};
    Aabb b;
    for (double h : {h0, h1}) {
        const double r = c.baseRadius + (c.apexRadius - c.baseRadius) * (h / length);
        const Vec3 centre = c.base + h * unit;
        b.grow(Aabb{centre - r * reach, centre + r * reach});
    }
    return b;
}

void conePieceRange(float length, std::uint32_t piece, std::uint32_t pieces, float& start, float& end) {
    auto boundary = [&](std::uint32_t i) { return static_cast<float>(double(length) * double(i) / double(pieces)); };
    start = piece == 0 ? 0.0f : boundary(piece);
    end = piece + 1 == pieces ? length : std::nextafter(boundary(piece + 1), -std::numeric_limits<float>::infinity());
}

std::vector<BvhReference> bvhReferences(const Scene& scene, const std::vector<PrimitiveRef>& refs,
                                        const ReferenceSplitting& settings) {
    std::vector<BvhReference> out;
    out.reserve(refs.size());
    for (const PrimitiveRef& ref : refs) {
        if (ref.kind != PrimitiveKind::Cone || settings.maxPieces <= 1) {
            out.push_back({ref, 0, 1, boundsOf(scene, ref)});
            continue;
        }
        const Cone& c = scene.cones[ref.index];
        const std::uint32_t pieces = conePieces(c, settings);
        if (pieces == 1) {
            out.push_back({ref, 0, 1, boundsOf(c)});
            continue;
        }
        for (std::uint32_t i = 0; i < pieces; ++i) {
            out.push_back({ref, i, pieces, conePieceBounds(c, double(i) / pieces, double(i + 1) / pieces)});
        }
    }
    return out;
}

}  // namespace eclair
