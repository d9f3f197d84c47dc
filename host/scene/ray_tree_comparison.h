// ray_tree_comparison.h — two ray trees of the same sample set side by side node by node (the CPU
// reference's and the one the Vulkan kernel recorded): `eclair explain`'s GPU columns.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/ray_tree.h"

namespace eclair {

// One value of a node in both trees; scalars use x only. difference: the largest absolute
// component difference (gpu - cpu).
struct ComparedValue {
    const char* name;  // "weight", "distance", "origin", "direction", "ambient", "local", "mirror", "refract";
                       // lights: "n_dot_l", "v_dot_r", "attenuation", "transmittance", "w", "diffuse", "specular"
    bool vector = false;
    Vec3 cpu{0.0}, gpu{0.0};
    double difference = 0.0;
};

// One light's terms at a node in both trees (LightTerm; an area light's means over its samples).
struct ComparedLight {
    bool area = false;
    std::uint32_t index = 0;  // into scene.pointLights or scene.areaLights
    std::vector<ComparedValue> values;  // "n_dot_l" ... "specular"; N·L only when the CPU's is behind
};

struct ComparedNode {
    std::string path;  // "camera", "camera/reflected/refracted", ...
    const RayNode* cpu = nullptr;
    const RayNode* gpu = nullptr;
    std::vector<ComparedValue> values;  // those both trees set (the child factors only below max_depth)
    std::vector<ComparedLight> lights;  // the lights both trees hold, the CPU tree's order
};

struct RayTreeComparison {
    std::vector<ComparedNode> nodes;    // depth first, the CPU tree's order
    std::vector<std::string> problems;  // shape mismatches: a node one tree has and the other not,
                                        // or a different kind, depth or surface hit, or a light
                                        // one node holds and the other not
};

// Pairs `gpu`'s nodes with `cpu`'s by their place in the tree (mirror or refracted child of the
// same parent). The CPU tree's cut nodes (max_depth, min_weight) have no GPU counterpart.
RayTreeComparison compareRayTrees(const RayNode& cpu, const RayNode& gpu);

}  // namespace eclair
