// ray_hit.glsl — closest hit and shadow transmittance over the scene: the bounded primitives
// through the BVH (leaf order = primitive buffer order), the unbounded planes one by one.
// Primitive kinds the scene lacks are specialised away (kSpheres, kTriangles, kCones).
#ifndef ECLAIR_RAY_HIT_GLSL
#define ECLAIR_RAY_HIT_GLSL

#include "instruments.glsl"
#include "naive_techniques.glsl"
#include "occluder_cache.glsl"
#include "path_signature.h"
#include "primitive_tests.glsl"

struct HitRecord {
    float t;         // distance along the unit direction
    uint kind;       // kPrimitiveSphere / Triangle / Cone, or kSurfacePlane (surfaceId's kinds)
    uint index;      // into primitives[] or planes[]
    vec3 weights;    // barycentric weights of a triangle hit
};

// What the shading needs at a hit, evaluated once after the search.
struct SurfaceHit {
    vec3 point;          // the hit point: refined for spheres and cones, interpolated on triangles
    vec3 error;          // per-axis bound on point's absolute error (spawn_offset.glsl)
    vec3 normal;         // geometric unit normal, to the outside
    vec3 shadingNormal;  // interpolated for smooth triangles, on the side of `normal`
    uint material;
};

// The ray as the traversal uses it, with its per-ray set-up done once.
struct TraversalRay {
    vec3 origin;
    vec3 direction;
    vec3 invDirection;
    TriangleRay triangle;
};

// 1 / d with every component at least 2^-80 in magnitude (sign kept), so the slab test never
// computes 0 * infinity (Aila and Laine).
vec3 safeInverse(vec3 d) {
    const float tiny = 8.271806e-25f;  // 2^-80
    return 1.0f / vec3(abs(d.x) > tiny ? d.x : (d.x < 0.0f ? -tiny : tiny),
                       abs(d.y) > tiny ? d.y : (d.y < 0.0f ? -tiny : tiny),
                       abs(d.z) > tiny ? d.z : (d.z < 0.0f ? -tiny : tiny));
}

TraversalRay traversalRay(vec3 o, vec3 d) {
    TraversalRay r;
    r.origin = o;
    r.direction = d;
    r.invDirection = naive(kNaiveInverse) ? 1.0f / d : safeInverse(d);
    if (kTriangles) r.triangle = triangleRay(d);
    return r;
}

// Entry distance into [lo, hi] within [0, tMax], or kInfinity on a miss. `<=` keeps flat boxes.
// The far distances are enlarged by 1 + 2 gamma(3), the bound on their rounding error (Ize,
// "Robust BVH Ray Traversal", JCGT 2013): a ray through a box corner, aimed at a triangle vertex
// there, still enters the box. (lo - o) * invD rather than fma(lo, invD, -o * invD): the latter
// loses the error bound far from the origin. Its distances are never NaN (safeInverse keeps 1/d
// finite; the boxes and the origin are finite): lesser and greater are min and max there.
const float kSlabFarScale = 1.00000036f;  // 1 + 2 gamma(3), gamma(n) = n u / (1 - n u), u = 2^-24
float slabEntry(vec3 lo, vec3 hi, TraversalRay r, float tMax) {
    vec3 t0 = (lo - r.origin) * r.invDirection;
    vec3 t1 = (hi - r.origin) * r.invDirection;
    vec3 tNear = lesser(t0, t1);
    vec3 tFar = greater(t0, t1) * (naive(kNaiveSlab) ? 1.0f : kSlabFarScale);
    float enter = greater(greater(tNear.x, tNear.y), greater(tNear.z, 0.0f));
    float leave = lesser(lesser(tFar.x, tFar.y), lesser(tFar.z, tMax));
    return enter <= leave ? enter : kInfinity;
}

float childEntry(uint ref, vec3 lo, vec3 hi, TraversalRay r, float tMax) {
    return ref == kBvhEmptyChild ? kInfinity : slabEntry(lo, hi, r, tMax);
}

#include "packet_traversal.glsl"

// kNaiveBruteForce, the BVH's oracle: every primitive in leaf order, as leaves of the largest size
// a child reference holds; this is the one starting at `first`.
uint bruteForceLeaf(uint first) {
    return bvhLeafRef(first, min(kBvhMaxLeafSize, frame.primitiveCount - first));
}

uint primitiveKind(Primitive p) { return p.tag >> kPrimitiveKindShift; }
uint primitiveMaterial(uint tag) { return tag & kPrimitiveMaterialMask; }

// Kind tests that fold to `true` when the scene has only that kind.
bool isSphere(uint kind) { return kSpheres && (kind == kPrimitiveSphere || (!kTriangles && !kCones)); }
bool isTriangle(uint kind) { return kTriangles && (kind == kPrimitiveTriangle || (!kSpheres && !kCones)); }
bool isCone(uint kind) { return kCones && (kind == kPrimitiveCone || (!kSpheres && !kTriangles)); }

// The closest of hit and primitive i's hits with t > 0.
void hitPrimitive(uint i, TraversalRay r, inout HitRecord hit) {
    Primitive p = primitiveAt(i);
    uint kind = primitiveKind(p);
    if (isSphere(kind)) {
        countClosestHitTest(kTraversalTestSphere);
        float t0, t1;
        if (!sphereRoots(p.a, p.b.x, r.origin, r.direction, t0, t1)) return;
        float t = t0 > 0.0f ? t0 : t1;
        if (t > 0.0f && t < hit.t) {
            hit.t = t;
            hit.kind = kPrimitiveSphere;
            hit.index = i;
        }
    } else if (isTriangle(kind)) {
        countClosestHitTest(kTraversalTestTriangle);
        float t;
        vec3 weights;
        if (triangleHit(p.a, p.b.xyz, p.c.xyz, r.origin, r.triangle, hit.t, t, weights)) {
            hit.t = t;
            hit.kind = kPrimitiveTriangle;
            hit.index = i;
            hit.weights = weights;
        }
    } else if (isCone(kind)) {
        countClosestHitTest(kTraversalTestCone);
        float t0, t1;
        bvec2 valid;
        if (!coneRoots(p, r.origin, r.direction, t0, t1, valid)) return;
        float t = valid.x && t0 > 0.0f ? t0 : (valid.y ? t1 : -1.0f);
        if (t > 0.0f && t < hit.t) {
            hit.t = t;
            hit.kind = kPrimitiveCone;
            hit.index = i;
        }
    }
}

// hitPrimitive over up to two leaves, `first` (`count` primitives) then `second` (`count2`), in
// one loop: lavapipe runs every loop body at least once, masked, so one loop per node, not two.
void hitLeaves(uint first, uint count, uint second, uint count2, TraversalRay r, inout HitRecord hit) {
    for (uint k = 0u; k < count + count2; ++k) {
        countLoopIteration();
        hitPrimitive(k < count ? first + k : second + (k - count), r, hit);
    }
}

// The node stack of closestPrimitiveHit and shadowTransmittance (one walk at a time).
uint gTraversalStack[kBvhStackSize];
uint gTraversalStackSize = 0u;

// One step of every walk, after a node whose interior children the ray enters (`left`, `right`;
// the leaves among its children tested or batched): of two the one visited first (`leftFirst`)
// becomes `node` and the other is pushed, one becomes `node`, or the next is popped. False when
// the stack is empty: the walk is done.
bool nextNode(BvhNode n, bool left, bool right, bool leftFirst, inout uint node) {
    if (left && right) {
        gTraversalStack[gTraversalStackSize++] = leftFirst ? n.rightRef : n.leftRef;
        node = leftFirst ? n.leftRef : n.rightRef;
    } else if (left || right) {
        node = left ? n.leftRef : n.rightRef;
    } else {
        if (gTraversalStackSize == 0u) return false;
        node = gTraversalStack[--gTraversalStackSize];
    }
    return true;
}

// Where a ray enters node n's children within [0, tMax] (kInfinity: it does not), and which of
// the entered ones are leaves.
struct ChildEntries {
    float tLeft, tRight;
    bool left, right, leftLeaf, rightLeaf;
};

ChildEntries childEntries(BvhNode n, TraversalRay r, float tMax) {
    ChildEntries e;
    e.tLeft = childEntry(n.leftRef, n.leftMin, n.leftMax, r, tMax);
    e.tRight = childEntry(n.rightRef, n.rightMin, n.rightMax, r, tMax);
    e.left = e.tLeft < kInfinity;
    e.right = e.tRight < kInfinity;
    e.leftLeaf = e.left && bvhIsLeaf(n.leftRef);
    e.rightLeaf = e.right && bvhIsLeaf(n.rightRef);
    return e;
}

// Whether a walk visits the left of two entered children first: a closest-hit ray the one it
// enters first (a hit there shrinks tMax for the other); a shadow ray the one it enters last.
// A shadow ray leaves the surface towards the light, so the boxes it enters first hold that
// surface's neighbours, which seldom block it; its occluders lie farther on. Kernel instructions,
// far child first against near (the queued walk, 128²): gears-sf2 -5.5 %, rings-sf2 -3.2 %, the
// bunny with shadows -3.7 % (160×120), mount-sf3 -0.8 %, tree-sf3 -0.5 %, balls-sf2 -0.4 %; the
// former walk: gears -7.1 %, rings -1.4 %, the bunny +0.6 %. An opaque occluder gives the same
// answer in either order; transparent ones multiply their filters in another order.
bool leftChildFirst(ChildEntries e, uint rayClass) {
    return (rayClass == kTraversalClassShadow) != (e.tLeft <= e.tRight);
}

// ---- Leaves in batches (kShadowLeafBatches, kClosestLeafBatches) -------------------------------
// lavapipe runs every loop body at least once, masked: a walk that tests the leaves it enters in
// the node step that enters them pays a (masked) primitive test in every step, 26 steps for 5
// real tests on a bunny shadow ray. Batched, a walk takes node steps until the ray holds entered
// leaves, then tests them in one loop. With kSpeculativeLeaves the steps go on until every lane
// of the subgroup holds a leaf or is done, those holding leaves stepping on while they have room
// (Aila and Laine's speculative while-while traversal, "Understanding the Efficiency of Ray
// Traversal on GPUs", 2009), so the leaf loop runs once for the subgroup's leaves, not once for
// each lane's. A shadow ray tests the same leaves in the same order as without (the same
// transmittance, bit for bit); a closest-hit walk may enter more, as its hit distance shrinks
// only between batches, and finds the same closest hit. Not the default any more: queued leaves
// (below) cost fewer instructions on every scene where batches were the default (rings-sf2,
// gears-sf2, the bunny; defaultCoherence, kernel_specialization.h).

// Leaves entered and not yet tested, in the order entered: up to four, as a step adds at most
// two and a walk steps on only while it holds at most two.
struct LeafBatch {
    uvec4 first;  // each leaf's first primitive
    uvec4 end;    // the batch's primitives up to and including each leaf; past size, all of them
    uint size;
};

void addLeaf(inout LeafBatch b, uint ref) {
    b.first[b.size] = bvhLeafFirst(ref);
    b.end = mix(b.end, uvec4(b.end.w + bvhLeafCount(ref)), greaterThanEqual(uvec4(0u, 1u, 2u, 3u), uvec4(b.size)));
    ++b.size;
}

// The k-th primitive of the batch, k < b.end.w.
uint batchPrimitive(LeafBatch b, uint k) {
    return k < b.end.x   ? b.first.x + k
           : k < b.end.y ? b.first.y + (k - b.end.x)
           : k < b.end.z ? b.first.z + (k - b.end.y)
                         : b.first.w + (k - b.end.z);
}

// Node steps of a walk at `node` within [0, tMax] (counted as `rayClass`'s) until the ray holds
// a leaf (or, kSpeculativeLeaves, until the subgroup's lanes do): the leaves entered, in order.
// `walking` turns false when the stack runs out.
LeafBatch nextLeafBatch(TraversalRay r, float tMax, uint rayClass, inout uint node, inout bool walking) {
    LeafBatch batch = LeafBatch(uvec4(0u), uvec4(0u), 0u);
    while (true) {
        const bool hungry = walking && batch.size == 0u;
        if (kSpeculativeLeaves ? !subgroupAny(hungry) : !hungry) break;
        // Counted by the lanes that step only: a hungry lane always does, so each iteration the
        // subgroup runs is counted at least once (kLoopGuardLimit's bound), and lanes waiting
        // with a full batch do not inflate the subgroup's sum.
        if (!walking || batch.size > 2u) continue;
        countLoopIteration();
        BvhNode n = bvhNodeAt(node);
        countTraversal(rayClass, kTraversalTestNode);
        const ChildEntries e = childEntries(n, r, tMax);
        if (e.leftLeaf) addLeaf(batch, n.leftRef);
        if (e.rightLeaf) addLeaf(batch, n.rightRef);
        walking = nextNode(n, e.left && !e.leftLeaf, e.right && !e.rightLeaf, leftChildFirst(e, rayClass), node);
    }
    return batch;
}

// hitPrimitive over the batch's leaves in one loop.
void hitLeafBatch(LeafBatch b, TraversalRay r, inout HitRecord hit) {
    for (uint k = 0u; k < b.end.w; ++k) {
        countLoopIteration();
        hitPrimitive(batchPrimitive(b, k), r, hit);
    }
}

// ---- Leaves queued (kClosestLeavesQueued, kShadowLeavesQueued) -------------------------------
// The cheaper answer to the same masked leaf loop: an entered leaf is a child like any other, one
// of two entered children visited next (leftChildFirst) and the other pushed, leaf or not. A walk
// takes node steps (one loop) until the child it is at is a leaf, tests that leaf (a second loop), and
// goes on from the stack; the leaf loop runs once per leaf entered instead of once per node step,
// with no batch to keep. Lanes that reach a leaf wait for the subgroup's others to reach theirs
// (letting them step on instead, Aila and Laine's speculation, cost 13 % more instructions on the
// bunny). The default on CPU devices (defaultCoherence): a masked leaf iteration was 27 % of the
// bunny's camera-ray kernel for 0.53 real triangle tests a ray. The closest hit is the same; of
// two at exactly the same distance the one tested first wins, as with batches; a shadow ray's
// filters may be multiplied in another order (transparent shadows only).

// The stack's top child reference, popped; kBvhEmptyChild when the stack is empty.
uint popTraversalRef() {
    return gTraversalStackSize == 0u ? kBvhEmptyChild : gTraversalStack[--gTraversalStackSize];
}

// Node steps within [0, tMax] (counted as `rayClass`'s) from child reference `next` until it is a
// leaf: that leaf, or kBvhEmptyChild (which has the leaf bit) once the stack runs out.
uint walkToLeaf(TraversalRay r, float tMax, uint rayClass, uint next) {
    while (!bvhIsLeaf(next)) {
        countLoopIteration();
        BvhNode n = bvhNodeAt(next);
        countTraversal(rayClass, kTraversalTestNode);
        const ChildEntries e = childEntries(n, r, tMax);
        const bool leftFirst = leftChildFirst(e, rayClass);
        // The child not visited next is written whether or not both were entered (a store that is
        // not masked by a branch: 1 % fewer instructions), and counted only if both were. The slot
        // is free: a walk at depth d holds at most d entries, and depth < kBvhStackSize.
        gTraversalStack[gTraversalStackSize] = leftFirst ? n.rightRef : n.leftRef;
        gTraversalStackSize += uint(e.left && e.right);
        if (e.left || e.right) {
            next = (e.left && (leftFirst || !e.right)) ? n.leftRef : n.rightRef;
        } else {
            next = popTraversalRef();
        }
    }
    return next;
}

// Closest bounded primitive: with kClosestLeavesQueued (the CPU default) leaves queued as above;
// else, the former walk, leaves tested as soon as their box is entered and of two interior
// children the nearer visited first and the farther pushed (or leaves in batches). Camera rays
// (`packet`) go as one packet per subgroup where kPacketTraversal (packet_traversal.glsl).
void closestPrimitiveHit(TraversalRay r, bool packet, inout HitRecord hit) {
    if (frame.bvhNodeCount == 0u) return;
    packet = kPacketTraversal && packet;
    if (naive(kNaiveBruteForce)) {
        for (uint first = 0u; first < frame.primitiveCount; first += kBvhMaxLeafSize) {
            countLoopIteration();
            uint leaf = bruteForceLeaf(first);
            hitLeaves(bvhLeafFirst(leaf), bvhLeafCount(leaf), 0u, 0u, r, hit);
        }
        return;
    }
    gTraversalStackSize = 0u;
    uint node = 0u;
    if (kClosestLeavesQueued && !packet) {
        while (true) {
            countLoopIteration();
            node = walkToLeaf(r, hit.t, gTraversalClass, node);
            if (node == kBvhEmptyChild) return;
            hitLeaves(bvhLeafFirst(node), bvhLeafCount(node), 0u, 0u, r, hit);
            node = popTraversalRef();
        }
    }
    if (kClosestLeafBatches && !packet) {
        bool walking = true;
        while (walking) {
            countLoopIteration();
            hitLeafBatch(nextLeafBatch(r, hit.t, gTraversalClass, node, walking), r, hit);
        }
        return;
    }
    while (true) {
        countLoopIteration();
        BvhNode n = bvhNodeAt(node);
        countClosestHitTest(kTraversalTestNode);
        float tLeft = childEntry(n.leftRef, n.leftMin, n.leftMax, r, hit.t);
        float tRight = childEntry(n.rightRef, n.rightMin, n.rightMax, r, hit.t);
        bool left = traversalEnters(tLeft < kInfinity, packet), right = traversalEnters(tRight < kInfinity, packet);
        // The leaves among the entered children, left then right, tested in one loop.
        bool leftLeaf = left && bvhIsLeaf(n.leftRef), rightLeaf = right && bvhIsLeaf(n.rightRef);
        uint leftCount = leftLeaf && tLeft < kInfinity ? bvhLeafCount(n.leftRef) : 0u;
        uint rightCount = rightLeaf && tRight < kInfinity ? bvhLeafCount(n.rightRef) : 0u;
        hitLeaves(bvhLeafFirst(n.leftRef), leftCount, bvhLeafFirst(n.rightRef), rightCount, r, hit);
        left = left && !leftLeaf;
        right = right && !rightLeaf;
        if (!nextNode(n, left, right, left && right && traversalLeftFirst(tLeft, tRight, packet), node)) break;
    }
}

// Closest hit with t > 0 of the unit-direction ray o + t d (`packet`: a camera ray, traced as a packet where kPacketTraversal).
bool closestHit(vec3 o, vec3 d, bool packet, out HitRecord hit) {
    hit.t = kInfinity;
    hit.kind = kSurfacePlane;
    hit.index = 0u;
    hit.weights = vec3(0.0f);
    closestPrimitiveHit(traversalRay(o, d), packet, hit);
    for (uint i = 0u; kPlanes && i < frame.planeCount; ++i) {
        countLoopIteration();
        countClosestHitTest(kTraversalTestPlane);
        float t = planeDistance(planeAt(i), o, d);
        if (t > 0.0f && t < hit.t) {
            hit.t = t;
            hit.kind = kSurfacePlane;
            hit.index = i;
        }
    }
    return hit.t < kInfinity;
}

// Normals and material at a hit found by closestHit for the ray o + t d.
SurfaceHit surfaceAt(HitRecord hit, vec3 o, vec3 d) {
    SurfaceHit s;
    if (hit.kind == kSurfacePlane) {
        const Plane plane = planeAt(hit.index);
        s.point = planeHitPoint(plane, o + hit.t * d, s.error);
        s.normal = normalize(plane.normal);
        s.shadingNormal = s.normal;
        s.material = plane.material;
        return s;
    }
    Primitive p = primitiveAt(hit.index);
    vec3 P = o + hit.t * d;
    s.material = primitiveMaterial(p.tag);
    // For quadrics, one Newton step on the implicit function along d from P itself: the
    // distance from o carries the cancellation error of the quadratic's constant term, the
    // residual at P does not, and the normal of a thin cylinder or small sphere is sensitive to it.
    // A sphere is refined only when o is more than 2 radii from its centre: the residual's own
    // rounding moves P by about ulp(r), which is worse than the root's error when o is close to a
    // large sphere (a ground sphere seen from just above: 0.99 against 0.33 ulp(R), S3).
    const bool refine = !naive(kNaiveRefinement);
    if (kSpheres && hit.kind == kPrimitiveSphere) {
        vec3 f = P - p.a, fromCentre = o - p.a;
        float slope = dot(f, d);
        bool far = dot(fromCentre, fromCentre) > 4.0f * p.b.x * p.b.x;
        if (refine && far && slope != 0.0f) P -= ((dot(f, f) - p.b.x * p.b.x) / (2.0f * slope)) * d;
        s.normal = normalize((P - p.a) / p.b.x);
        s.error = sphereHitError(p.a, p.b.x, P);
    } else if (kCones && hit.kind == kPrimitiveCone) {
        if (refine) P += coneNewtonStep(p, P, d) * d;
        s.normal = coneNormal(p, P);
        s.error = coneHitError(p, P);
    } else {
        s.normal = normalize(cross(p.b.xyz - p.a, p.c.xyz - p.a));
        P = triangleHitPoint(p.a, p.b.xyz, p.c.xyz, hit.weights, s.normal, s.error);
    }
    s.point = P;
    s.shadingNormal = s.normal;
    if (kSmoothNormals && hit.kind == kPrimitiveTriangle && (p.tag & kPrimitiveSmoothBit) != 0u) {
        VertexNormals n = vertexNormalsAt(hit.index);
        vec3 interpolated = hit.weights.x * n.n0.xyz + hit.weights.y * n.n1.xyz +
                            hit.weights.z * n.n2.xyz;
        float length2 = dot(interpolated, interpolated);
        if (length2 > 0.0f) {
            interpolated *= inversesqrt(length2);
            s.shadingNormal = dot(interpolated, s.normal) < 0.0f ? -interpolated : interpolated;
        }
    }
    return s;
}

// ---- Shadow rays -------------------------------------------------------------------------------

// Filter colour of one crossing of a surface: kt * Sd, or black for an opaque occluder.
vec3 crossingFilter(uint material) {
    Material m = materialAt(material);
    return kTransparentShadows ? m.kt * m.diffuse : vec3(0.0f);
}

// How often the shadow ray crosses primitive p in (0, tMax).
uint shadowCrossings(Primitive p, TraversalRay r, float tMax) {
    uint kind = primitiveKind(p);
    uint crossings = 0u;
    if (isSphere(kind)) {
        countTraversal(kTraversalClassShadow, kTraversalTestSphere);
        float t0, t1;
        if (sphereRoots(p.a, p.b.x, r.origin, r.direction, t0, t1)) {
            crossings = uint(t0 > 0.0f && t0 < tMax) + uint(t1 > 0.0f && t1 < tMax);
        }
    } else if (isTriangle(kind)) {
        countTraversal(kTraversalClassShadow, kTraversalTestTriangle);
        float t;
        vec3 weights;
        crossings = uint(triangleHit(p.a, p.b.xyz, p.c.xyz, r.origin, r.triangle, tMax, t, weights));
    } else if (isCone(kind)) {
        countTraversal(kTraversalClassShadow, kTraversalTestCone);
        float t0, t1;
        bvec2 valid;
        if (coneRoots(p, r.origin, r.direction, t0, t1, valid)) {
            crossings = uint(valid.x && t0 > 0.0f && t0 < tMax) + uint(valid.y && t1 > 0.0f && t1 < tMax);
        }
    }
    return crossings;
}

// Multiplies `transmittance` by the filter of every crossing of primitive i in (0, tMax); true
// once nothing gets through (and i is remembered as the light's occluder).
bool filterPrimitive(uint i, TraversalRay r, float tMax, inout vec3 transmittance) {
    Primitive p = primitiveAt(i);
    uint crossings = shadowCrossings(p, r, tMax);
    if (!kTransparentShadows && crossings > 0u) transmittance = vec3(0.0f);  // no loop to run masked
    for (uint c = 0u; kTransparentShadows && c < crossings; ++c) {
        countLoopIteration();
        transmittance *= crossingFilter(primitiveMaterial(p.tag));
    }
    if (crossings > 0u && transmittance == vec3(0.0f)) {
        rememberOccluder(i);
        return true;
    }
    return false;
}

// filterPrimitive over up to two leaves, `first` (`count` primitives) then `second` (`count2`),
// in one loop, until nothing gets through.
void filterLeaves(uint first, uint count, uint second, uint count2, TraversalRay r, float tMax,
                  inout vec3 transmittance) {
    for (uint k = 0u; k < count + count2; ++k) {
        countLoopIteration();
        uint i = k < count ? first + k : second + (k - count);
        if (filterPrimitive(i, r, tMax, transmittance)) return;
    }
}

// filterPrimitive over the batch's leaves in one loop, until nothing gets through.
void filterLeafBatch(LeafBatch b, TraversalRay r, float tMax, inout vec3 transmittance) {
    for (uint k = 0u; k < b.end.w; ++k) {
        countLoopIteration();
        if (filterPrimitive(batchPrimitive(b, k), r, tMax, transmittance)) return;
    }
}

// The light's cached occluder (occluder_cache.glsl) blocks this shadow ray completely.
bool cachedOccluderBlocks(TraversalRay r, float tMax) {
    uint i = cachedOccluder();
    if (i == kNoOccluder) return false;
    Primitive p = primitiveAt(i);
    if (shadowCrossings(p, r, tMax) == 0u || crossingFilter(primitiveMaterial(p.tag)) != vec3(0.0f)) return false;
    countOccluderCacheHit();
    return true;
}

// Fraction of light (per channel) that reaches o + tMax d from o: every surface crossing in
// (0, tMax) multiplies by its filter; once nothing gets through the search ends (any hit).
vec3 shadowTransmittance(vec3 o, vec3 d, float tMax) {
    vec3 transmittance = vec3(1.0f);
    for (uint i = 0u; kPlanes && i < frame.planeCount; ++i) {
        countLoopIteration();
        countTraversal(kTraversalClassShadow, kTraversalTestPlane);
        float t = planeDistance(planeAt(i), o, d);
        if (t > 0.0f && t < tMax) {
            transmittance *= crossingFilter(planeAt(i).material);
            if (transmittance == vec3(0.0f)) return transmittance;
        }
    }
    if (frame.bvhNodeCount == 0u) return transmittance;
    TraversalRay r = traversalRay(o, d);
    if (cachedOccluderBlocks(r, tMax)) return vec3(0.0f);
    if (naive(kNaiveBruteForce)) {
        for (uint first = 0u; first < frame.primitiveCount; first += kBvhMaxLeafSize) {
            countLoopIteration();
            uint leaf = bruteForceLeaf(first);
            filterLeaves(bvhLeafFirst(leaf), bvhLeafCount(leaf), 0u, 0u, r, tMax, transmittance);
            if (transmittance == vec3(0.0f)) return transmittance;
        }
        return transmittance;
    }

    gTraversalStackSize = 0u;
    uint node = 0u;
    if (kShadowLeavesQueued) {
        while (true) {
            countLoopIteration();
            node = walkToLeaf(r, tMax, kTraversalClassShadow, node);
            if (node == kBvhEmptyChild) return transmittance;
            filterLeaves(bvhLeafFirst(node), bvhLeafCount(node), 0u, 0u, r, tMax, transmittance);
            if (transmittance == vec3(0.0f)) return transmittance;
            node = popTraversalRef();
        }
    }
    if (kShadowLeafBatches) {
        bool walking = true;
        while (walking) {
            countLoopIteration();
            filterLeafBatch(nextLeafBatch(r, tMax, kTraversalClassShadow, node, walking), r, tMax, transmittance);
            if (transmittance == vec3(0.0f)) return transmittance;
        }
        return transmittance;
    }

    // The closest-hit loop's shape: leaves tested as soon as their box is entered, of two interior
    // children one visited next and the other pushed (one push per node instead of two): the one
    // the ray enters last first (leftChildFirst).
    while (true) {
        countLoopIteration();
        BvhNode n = bvhNodeAt(node);
        countTraversal(kTraversalClassShadow, kTraversalTestNode);
        const ChildEntries e = childEntries(n, r, tMax);
        filterLeaves(bvhLeafFirst(n.leftRef), e.leftLeaf ? bvhLeafCount(n.leftRef) : 0u,
                     bvhLeafFirst(n.rightRef), e.rightLeaf ? bvhLeafCount(n.rightRef) : 0u, r, tMax, transmittance);
        if (transmittance == vec3(0.0f)) return transmittance;
        if (!nextNode(n, e.left && !e.leftLeaf, e.right && !e.rightLeaf, leftChildFirst(e, kTraversalClassShadow), node)) break;
    }
    return transmittance;
}

#endif
