#include "bvh_invariants.h"

#include <vector>

#include "bvh_layout.h"

namespace eclair::test {

std::string bvhProblem(const Bvh& bvh, std::span<const Aabb> boxes, std::uint32_t maxLeaf) {
    const std::size_t primitives = boxes.size();
    if (bvh.order.size() != primitives) {
        return "leaf order has " + std::to_string(bvh.order.size()) + " entries for " + std::to_string(primitives) +
               " primitives";
    }
    std::vector<int> seen(primitives, 0);
    for (std::uint32_t p : bvh.order) {
        if (p >= primitives || seen[p]++ > 0) return "primitive " + std::to_string(p) + " out of range or twice in the leaf order";
    }
    if (primitives > 0 && bvh.nodes.empty()) return "no nodes for " + std::to_string(primitives) + " primitives";
    std::vector<int> covered(primitives, 0);
    for (std::size_t n = 0; n < bvh.nodes.size(); ++n) {
        const BvhNode& node = bvh.nodes[n];
        const std::string where = "node " + std::to_string(n) + ": ";
        for (std::size_t k = 0; k < 2; ++k) {
            const std::uint32_t ref = node.child[k];
            const Aabb& box = node.bounds[k];
            if (ref == gpu::kBvhEmptyChild) continue;
            if (gpu::bvhIsLeaf(ref)) {
                const std::uint32_t first = gpu::bvhLeafFirst(ref), count = gpu::bvhLeafCount(ref);
                if (count > maxLeaf) return where + "a leaf of " + std::to_string(count) + " primitives";
                if (std::size_t(first) + count > primitives) return where + "a leaf past the last primitive";
                for (std::uint32_t i = first; i < first + count; ++i) {
                    ++covered[i];
                    if (!box.contains(boxes[bvh.order[i]])) {
                        return where + "leaf box does not contain primitive " + std::to_string(bvh.order[i]);
                    }
                }
            } else {
                if (ref <= n || ref >= bvh.nodes.size()) return where + "child " + std::to_string(ref) + " out of depth-first order";
                const BvhNode& child = bvh.nodes[ref];
                if (!box.contains(child.bounds[0]) || !box.contains(child.bounds[1])) {
                    return where + "child box not inside its parent's";
                }
            }
        }
    }
    for (std::size_t i = 0; i < primitives; ++i) {
        if (covered[i] != 1) return "leaf slot " + std::to_string(i) + " covered " + std::to_string(covered[i]) + " times";
    }
    return "";
}

}  // namespace eclair::test
