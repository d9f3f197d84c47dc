// bvh_references.h — what the Vulkan backend's BVH is built over: each bounded primitive once, a
// long slanted cone as several pieces along its axis (reference splitting), each piece with its
// own tight box. A piece is the whole cone restricted to an axial range; the ranges of a cone's
// pieces partition its axis, so every hit of the cone is a hit of exactly one piece. The CPU
// reference builds over boundedPrimitives() itself and never sees pieces.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/aabb.h"
#include "scene/bounded_primitives.h"

namespace eclair {

struct BvhReference {
    PrimitiveRef primitive;
    std::uint32_t piece = 0;   // 0 to pieces - 1, from the cone's base
    std::uint32_t pieces = 1;  // 1 for spheres, triangles and unsplit cones
    Aabb bounds;
};

struct ReferenceSplitting {
    std::uint32_t maxPieces = 8;  // 1 turns splitting off
    // A cone takes one more piece while that shrinks its pieces' summed box area by at least this
    // share (the SAH's measure of how often rays test it).
    double minAreaGain = 0.1;
};

// The references of `refs`, in order, a cone's pieces next to each other.
std::vector<BvhReference> bvhReferences(const Scene& scene, const std::vector<PrimitiveRef>& refs,
                                        const ReferenceSplitting& settings = {});

// The box of the part of cone `c` between fractions f0 <= f1 of its axis from the base, grown by
// a margin along the axis that covers float32 rounding of the axial distance of a hit.
Aabb conePieceBounds(const Cone& c, double f0, double f1);

// Piece `piece` of `pieces`' axial range [start, end] in float32 distances from the base, for a
// cone of float32 length `length`: the first starts at 0, the last ends at `length`, and each
// other boundary b is float(b) for the piece above it and the float below for the one under it,
// so every float distance in [0, length] belongs to exactly one piece.
void conePieceRange(float length, std::uint32_t piece, std::uint32_t pieces, float& start, float& end);

}  // namespace eclair
