// stability_suite.h — `eclair-lab stability`: the hard numerical cases S1-S17 built as scenes,
// rendered on the Vulkan backend and the CPU reference, each measured against an exact answer and
// a gate (docs/stability.md lists them). The cases that read hit distances, hit points and path
// signatures are in stability_probes.h.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"
#include "vulkan/vulkan_context.h"

namespace eclair {

struct StabilityResult {
    std::string id;      // "S1" ...
    std::string metric;  // what is measured, with the worst case's parameters
    double vulkan = -1;  // -1: not run
    double cpu = -1;
    double gate = 0;     // pass when value <= gate; NaN: reported, not gated
    double vulkanGate = -1;  // >= 0: the Vulkan column's own gate (a metric in other units)
    bool gated() const { return gate == gate; }
    double gpuGate() const { return vulkanGate >= 0 ? vulkanGate : gate; }
    bool pass() const { return !gated() || ((vulkan < 0 || vulkan <= gpuGate()) && (cpu < 0 || cpu <= gate)); }
};

// The S7 case (watertight meshes): a 65 x 65 image and a height-field mesh, built around
// `centre`, whose vertices lie on every other pixel's camera ray at random depths (`seed`), so
// each interior pixel's ray passes exactly (before rounding) through a vertex or an edge. The
// mesh is grey (ambient only), the background magenta: a background pixel inside is a leak.
Scene vertexAimedMeshScene(const Vec3& centre, std::uint32_t seed);

// Runs every case; `context` null: CPU reference only.
std::vector<StabilityResult> runStabilitySuite(VulkanContext* context);

// Robustness against speed: the GPU metrics with one robust technique swapped for its naive
// alternative (gpu::kNaive* bits, 0 = all robust), and the Mrays/s of a timing scene.
struct RobustnessRow {
    std::string variant;
    std::uint32_t naive = 0;
    double farSphere = 0, acne = 0, leak = 0, watertight = 0, agreement = 0, agreementFar = 0;  // %
    double sphereDistance = 0;  // S2, relative
    double groundHeight = 0;    // S3, ulp(R)
    double nodeMisses = 0;      // S9, %
    double bruteForceMismatch = 0;  // S8, %
    double axisCost = 0;        // S10, ratio
    double invalidRays = 0;     // S11, %
    double thinCone = 0;        // S17, %
    double contact = 0;         // S6 contact shadow, %
    double slab = 0;            // S18, %
    double translated = 0;      // S19: % pixels > 1/255, agreement scene vs its translate by 1e4, 1e5
    double spawnWithin8 = 0;    // S5: % of spawned rays within 8 ulps of max|P|
    double mraysPerSecond = 0;
};
struct RobustnessOptions {
    int repeat = 3;      // timing rounds (0: no timing)
    bool quick = false;  // only each metric's worst case, no S14 (for the test)
};
std::vector<RobustnessRow> measureRobustness(VulkanContext& context, const RobustnessOptions& options);

struct StabilityOptions {
    std::string device;
    bool cpuOnly = false;
    bool robustnessOnly = false;  // only the robustness table, quick (each metric's worst case)
};

// Prints the table; exit status 0 when every gate passes, 1 otherwise.
int runStability(const StabilityOptions& options);

}  // namespace eclair
