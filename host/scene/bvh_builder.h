// bvh_builder.h — a binary BVH built on the host with binned SAH (Wald 2007), flattened depth
// first into the "two child boxes" node of Aila and Laine (2009, "Understanding the efficiency
// of ray traversal on GPUs"): a node holds both children's boxes, and a child that is a leaf is encoded in its reference, so
// a leaf never costs a node fetch. Primitives are reordered so each leaf is a contiguous range.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "bvh_layout.h"
#include "scene/aabb.h"

namespace eclair {

// Host form of one flattened node: each child is an interior node's index or a leaf, encoded as
// bvh_layout.h defines (gpu::bvhLeafRef); an unused slot has an empty box and gpu::kBvhEmptyChild.
struct BvhNode {
    std::array<Aabb, 2> bounds;
    std::array<std::uint32_t, 2> child{};
};

struct BvhSettings {
    int bins = 12;
    std::uint32_t maxLeafSize = 8;  // leaves above this are split even when SAH prefers a leaf;
                                    // at most gpu::kBvhMaxLeafSize
    double traversalCost = 1.0;     // C_trav
    double intersectionCost = 1.0;  // C_int
    unsigned threads = 0;           // 0: one per hardware thread; the tree is the same for any number
};

struct BvhStats {
    std::size_t nodes = 0;
    std::size_t leaves = 0;
    int depth = 0;                  // interior nodes on the longest root-to-leaf path
    std::uint32_t maxLeafSize = 0;
    double meanLeafSize = 0.0;
    double sahCost = 0.0;           // C_trav sum(A_interior) + C_int sum(N A_leaf), over A_root
    double buildMilliseconds = 0.0;
};

struct Bvh {
    std::vector<BvhNode> nodes;            // depth first, root at 0; empty for no primitives
    std::vector<std::uint32_t> order;      // leaf order -> index of the input primitive
    BvhStats stats;
};

// Builds over the primitives' bounds. Throws UnsupportedError for more primitives than a child
// reference can address (gpu::kBvhMaxFirst).
Bvh buildBvh(std::span<const Aabb> primitives, const BvhSettings& settings = {});

}  // namespace eclair
