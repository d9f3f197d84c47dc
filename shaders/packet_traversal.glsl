// packet_traversal.glsl — kPacketTraversal: the camera rays of a subgroup walk the BVH as one
// packet (how Embree's packets use a SIMD CPU). One node stack for the whole subgroup: a child is
// entered when any lane's ray enters its box (subgroupAny), a leaf is tested by the lanes whose
// ray enters it, and the nearer child first by the lanes' majority. Every lane still visits every
// node its own ray would, so each finds its own closest hit; only the order differs. Included by
// ray_hit.glsl; off (compiled out) unless the device and GpuRenderOptions turn it on.
#ifndef ECLAIR_PACKET_TRAVERSAL_GLSL
#define ECLAIR_PACKET_TRAVERSAL_GLSL

void hitLeaf(uint ref, TraversalRay r, inout HitRecord hit);

// The subgroup's lanes for which `b` holds.
uint lanesWhere(bool b) { return subgroupBallotBitCount(subgroupBallot(b)); }

void packetClosestPrimitiveHit(TraversalRay r, inout HitRecord hit) {
    uint stack[kBvhStackSize];
    uint stackSize = 0u;
    uint node = 0u;
    while (true) {
        countLoopIteration();
        BvhNode n = bvhNodeAt(node);
        countClosestHitTest(kTraversalTestNode);
        float tLeft = childEntry(n.leftRef, n.leftMin, n.leftMax, r, hit.t);
        float tRight = childEntry(n.rightRef, n.rightMin, n.rightMax, r, hit.t);
        bool left = subgroupAny(tLeft < kInfinity), right = subgroupAny(tRight < kInfinity);
        if (left && bvhIsLeaf(n.leftRef)) {
            if (tLeft < kInfinity) hitLeaf(n.leftRef, r, hit);
            left = false;
        }
        if (right && bvhIsLeaf(n.rightRef)) {
            if (tRight < kInfinity) hitLeaf(n.rightRef, r, hit);
            right = false;
        }
        if (left && right) {
            bool leftFirst = lanesWhere(tLeft < tRight) >= lanesWhere(tRight < tLeft);
            stack[stackSize++] = leftFirst ? n.rightRef : n.leftRef;
            node = leftFirst ? n.leftRef : n.rightRef;
        } else if (left || right) {
            node = left ? n.leftRef : n.rightRef;
        } else {
            if (stackSize == 0u) break;
            node = stack[--stackSize];
        }
    }
}

#endif
