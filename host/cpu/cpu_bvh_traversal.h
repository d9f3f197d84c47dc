// cpu_bvh_traversal.h — the CPU reference's own walk of a flattened Bvh, in double precision:
// nearest child first for closest hits, any order for occlusion. Primitive tests are callbacks,
// so the same walk serves every primitive kind.
#pragma once

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "cpu/cpu_ray.h"
#include "scene/bvh_builder.h"
#include "scene/errors.h"

namespace eclair::cpu {

// Entry distance of the ray into `box` within [0, tMax], or +infinity on a miss. An axis with a
// zero direction component is inside its slab or misses outright (no 0 * infinity). Each far
// distance is enlarged by 1 + 2 gamma(3), the bound on its rounding error (Ize, "Robust BVH Ray
// Traversal", JCGT 2013), so a ray through a box's corner or edge, aimed at a triangle vertex
// there, still enters the box.
inline double slabEntry(const Aabb& box, const Ray& ray, double tMax) {
    constexpr double kEpsilon = std::numeric_limits<double>::epsilon() * 0.5;
    constexpr double kGamma3 = 3.0 * kEpsilon / (1.0 - 3.0 * kEpsilon);
    constexpr double kFarScale = 1.0 + 2.0 * kGamma3;
    if (box.empty()) return std::numeric_limits<double>::infinity();
    double tNear = 0.0, tFar = tMax;
    for (int a = 0; a < 3; ++a) {
        const double o = ray.origin[a], d = ray.direction[a];
        if (d == 0.0) {
            if (o < box.min[a] || o > box.max[a]) return std::numeric_limits<double>::infinity();
            continue;
        }
        double t0 = (box.min[a] - o) / d, t1 = (box.max[a] - o) / d;
        if (t0 > t1) std::swap(t0, t1);
        tNear = std::max(tNear, t0);
        tFar = std::min(tFar, t1 * kFarScale);
        if (tNear > tFar) return std::numeric_limits<double>::infinity();
    }
    return tNear;
}

// Visits leaves whose boxes the ray enters before `tMax`, nearest first. `visit(first, count,
// tMax)` tests primitives [first, first + count) of the leaf order and shrinks tMax on a hit.
template <typename Visit>
void walkBvhNearestFirst(const Bvh& bvh, const Ray& ray, double& tMax, Visit&& visit) {
    if (bvh.nodes.empty()) return;
    constexpr double kMiss = std::numeric_limits<double>::infinity();
    // At most one pending entry per level; any depth (the GPU is limited, the reference is not).
    thread_local std::vector<std::pair<std::uint32_t, double>> storage;  // (node, entry distance)
    if (storage.size() < std::size_t(bvh.stats.depth) + 2) storage.resize(std::size_t(bvh.stats.depth) + 2);
    std::pair<std::uint32_t, double>* stack = storage.data();
    int size = 0;
    std::uint32_t node = 0;
    for (;;) {
        const BvhNode& n = bvh.nodes[node];
        const double t[2] = {slabEntry(n.bounds[0], ray, tMax), slabEntry(n.bounds[1], ray, tMax)};
        const int nearSlot = t[1] < t[0] ? 1 : 0;
        const int order[2] = {nearSlot, 1 - nearSlot};
        // Leaves are tested at once, near first; interior children are pushed far first so the
        // near one is popped next.
        for (int k : order) {
            std::uint32_t ref = n.child[static_cast<std::size_t>(k)];
            if (ref == gpu::kBvhEmptyChild) continue;
            if (t[k] != kMiss && gpu::bvhIsLeaf(ref) && t[k] <= tMax) {
                visit(gpu::bvhLeafFirst(ref), gpu::bvhLeafCount(ref), tMax);
            }
        }
        for (int k : {order[1], order[0]}) {
            std::uint32_t ref = n.child[static_cast<std::size_t>(k)];
            if (ref != gpu::kBvhEmptyChild && t[k] != kMiss && !gpu::bvhIsLeaf(ref)) stack[size++] = {ref, t[k]};
        }
        // Pop the next subtree still in front of the closest hit.
        for (;;) {
            if (size == 0) return;
            auto [next, entry] = stack[--size];
            if (entry <= tMax) {
                node = next;
                break;
            }
        }
    }
}

// Visits every leaf whose box the ray enters within [0, tMax], in no particular order, while
// `visit(first, count)` returns true (an occlusion query stops at the first opaque hit).
template <typename Visit>
void walkBvhAll(const Bvh& bvh, const Ray& ray, double tMax, Visit&& visit) {
    if (bvh.nodes.empty()) return;
    constexpr double kMiss = std::numeric_limits<double>::infinity();
    // Both children may be pushed at each level: at most depth + 1 entries.
    thread_local std::vector<std::uint32_t> storage;
    if (storage.size() < 2 * std::size_t(bvh.stats.depth) + 2) storage.resize(2 * std::size_t(bvh.stats.depth) + 2);
    std::uint32_t* stack = storage.data();
    int size = 0;
    stack[size++] = 0;
    while (size > 0) {
        const BvhNode& n = bvh.nodes[stack[--size]];
        for (std::size_t k = 0; k < 2; ++k) {
            std::uint32_t ref = n.child[k];
            if (ref == gpu::kBvhEmptyChild || slabEntry(n.bounds[k], ray, tMax) == kMiss) continue;
            if (!gpu::bvhIsLeaf(ref)) {
                stack[size++] = ref;
            } else if (!visit(gpu::bvhLeafFirst(ref), gpu::bvhLeafCount(ref))) {
                return;
            }
        }
    }
}

}  // namespace eclair::cpu
