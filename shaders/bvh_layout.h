// bvh_layout.h — the child reference of a BVH node (BvhNode::leftRef / rightRef), as the host's
// builder writes it and both backends' traversals read it. Read by g++ (namespace gpu) and
// glslangValidator alike, like gpu_types.h, which includes it.
//
// A reference is an interior node's index, or a leaf:
//   bit 31      kBvhLeafBit
//   bits 27-30  primitive count - 1 (1 to kBvhMaxLeafSize primitives)
//   bits 0-26   first primitive, in leaf order (at most kBvhMaxFirst)
// kBvhEmptyChild marks an unused child slot. No leaf equals it: a scene has at most kBvhMaxFirst
// primitives (the builder refuses more), so a leaf's first is at most kBvhMaxFirst - count.
#ifndef ECLAIR_BVH_LAYOUT_H
#define ECLAIR_BVH_LAYOUT_H

#include "shared_format.h"

ECLAIR_FORMAT_BEGIN

ECLAIR_CONST uint kBvhLeafBit = 0x80000000u;
ECLAIR_CONST uint kBvhCountShift = 27u;
ECLAIR_CONST uint kBvhCountMask = 0xFu;        // count - 1, above kBvhCountShift
ECLAIR_CONST uint kBvhFirstMask = 0x07FFFFFFu;  // the first primitive, below kBvhCountShift
ECLAIR_CONST uint kBvhMaxLeafSize = kBvhCountMask + 1u;
ECLAIR_CONST uint kBvhMaxFirst = kBvhFirstMask;
ECLAIR_CONST uint kBvhEmptyChild = 0xFFFFFFFFu;

ECLAIR_FUNCTION bool bvhIsLeaf(uint ref) { return (ref & kBvhLeafBit) != 0u; }
ECLAIR_FUNCTION uint bvhLeafFirst(uint ref) { return ref & kBvhFirstMask; }
ECLAIR_FUNCTION uint bvhLeafCount(uint ref) { return ((ref >> kBvhCountShift) & kBvhCountMask) + 1u; }
// count in [1, kBvhMaxLeafSize], first <= kBvhMaxFirst.
ECLAIR_FUNCTION uint bvhLeafRef(uint first, uint count) {
    return kBvhLeafBit | ((count - 1u) << kBvhCountShift) | first;
}

#ifdef __cplusplus
// The three fields tile the word, and the largest leaf round-trips.
static_assert((kBvhFirstMask & (kBvhCountMask << kBvhCountShift)) == 0u && (kBvhFirstMask & kBvhLeafBit) == 0u &&
              ((kBvhCountMask << kBvhCountShift) & kBvhLeafBit) == 0u);
static_assert((kBvhLeafBit | (kBvhCountMask << kBvhCountShift) | kBvhFirstMask) == 0xFFFFFFFFu);
static_assert(bvhLeafCount(bvhLeafRef(kBvhMaxFirst, kBvhMaxLeafSize)) == kBvhMaxLeafSize);
static_assert(bvhLeafFirst(bvhLeafRef(kBvhMaxFirst, 1u)) == kBvhMaxFirst && bvhIsLeaf(bvhLeafRef(0u, 1u)));
// The last full leaf of a largest scene is not the empty slot.
static_assert(bvhLeafRef(kBvhMaxFirst - kBvhMaxLeafSize, kBvhMaxLeafSize) != kBvhEmptyChild);
#endif
ECLAIR_FORMAT_END

#endif  // ECLAIR_BVH_LAYOUT_H
