// bvh_builder.h — a binary BVH built on the host with binned SAH (Wald 2007), flattened depth
// first into the "two child boxes" node of Aila and Laine (2009, "Understanding the efficiency
// of ray traversal on GPUs"): a node holds both children's boxes, and a child that is a leaf is encoded in its reference, so
// a leaf never costs a node fetch. Primitives are reordered so each leaf is a contiguous range.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "scene/aabb.h"

namespace eclair {

// Child reference: bit 31 = leaf; for a leaf, bits 27-30 = primitive count - 1 and bits 0-26 =
// first primitive (in leaf order); for an interior child, the node index.
struct BvhRef {
    static constexpr std::uint32_t kLeafBit = 0x80000000u;
    static constexpr std::uint32_t kMaxLeafSize = 16;
    static constexpr std::uint32_t kMaxFirst = (1u << 27) - 1;
    static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;  // an unused child slot

    static std::uint32_t leaf(std::uint32_t first, std::uint32_t count) {
        return kLeafBit | ((count - 1) << 27) | first;
    }
    static std::uint32_t interior(std::uint32_t node) { return node; }
    static bool isLeaf(std::uint32_t ref) { return (ref & kLeafBit) != 0; }
    static std::uint32_t first(std::uint32_t ref) { return ref & kMaxFirst; }
    static std::uint32_t count(std::uint32_t ref) { return ((ref >> 27) & 0xFu) + 1; }
};

// Host form of one flattened node; an unused child slot has an empty box and BvhRef::kEmpty.
struct BvhNode {
    std::array<Aabb, 2> bounds;
    std::array<std::uint32_t, 2> child{};
};

struct BvhSettings {
    int bins = 12;
    std::uint32_t maxLeafSize = 8;  // leaves above this are split even when SAH prefers a leaf
    double traversalCost = 1.0;     // C_trav
    double intersectionCost = 1.0;  // C_int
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
// reference can address.
Bvh buildBvh(std::span<const Aabb> primitives, const BvhSettings& settings = {});

}  // namespace eclair
