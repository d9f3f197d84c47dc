// ray_tree_comparison.h — two ray trees of the same sample set side by side node by node (the CPU
// reference's and the one the Vulkan kernel recorded): `eclair explain`'s GPU columns.
#pragma once

#include <string>
#include <vector>

#include "scene/ray_tree.h"

namespace eclair {

// One value of a node in both trees; scalars use x only. difference: the largest absolute
// component difference (gpu - cpu).
struct ComparedValue {
    const char* name;  // "weight", "distance", "origin", "direction", "ambient", "local", "mirror", "refract"
    bool vector = false;
    Vec3 cpu{0.0}, gpu{0.0};
    double difference = 0.0;
};

struct ComparedNode {
    std::string path;  // "camera", "camera/reflected/refracted", ...
    const RayNode* cpu = nullptr;
    const RayNode* gpu = nullptr;
    std::vector<ComparedValue> values;  // those both trees set (the child factors only below max_depth)
};

struct RayTreeComparison {
    std::vector<ComparedNode> nodes;    // depth first, the CPU tree's order
    std::vector<std::string> problems;  // shape mismatches: a node one tree has and the other not,
                                        // or a different kind, depth or surface hit
};

// Pairs `gpu`'s nodes with `cpu`'s by their place in the tree (mirror or refracted child of the
// same parent). The CPU tree's cut nodes (max_depth, min_weight) have no GPU counterpart.
RayTreeComparison compareRayTrees(const RayNode& cpu, const RayNode& gpu);

}  // namespace eclair
