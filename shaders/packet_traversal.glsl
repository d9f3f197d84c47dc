// packet_traversal.glsl — kPacketTraversal: the camera rays of a subgroup walk the BVH as one
// packet (how Embree's packets use a SIMD CPU). closestPrimitiveHit keeps one node stack for
// the subgroup: a child is entered when any lane's ray enters its box, a leaf is tested by the
// lanes whose ray enters it, and the nearer child goes first by the lanes' majority. Every lane
// still visits every node its own ray would, so each finds its own closest hit; only the order
// differs. With `packet` false (always, unless kCoherencePacket) these are the single ray's rules.
#ifndef ECLAIR_PACKET_TRAVERSAL_GLSL
#define ECLAIR_PACKET_TRAVERSAL_GLSL

// The subgroup's lanes for which `b` holds.
uint lanesWhere(bool b) { return subgroupBallotBitCount(subgroupBallot(b)); }

// Whether to enter a child that this ray `enters`: in a packet, when any lane's ray does.
bool traversalEnters(bool enters, bool packet) { return packet ? subgroupAny(enters) : enters; }

// Whether the left of two entered children goes first: the nearer for this ray, or for most lanes.
bool traversalLeftFirst(float tLeft, float tRight, bool packet) {
    return packet ? lanesWhere(tLeft < tRight) >= lanesWhere(tRight < tLeft) : tLeft <= tRight;
}

#endif
