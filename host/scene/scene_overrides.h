// scene_overrides.h — what the command lines (eclair render, the lab's benchmarks) change in a
// loaded scene: image size, ray-tree depth, shadow rays, antialiasing. Applied in one place and
// checked by sceneProblem, so an override can never hand a backend an invalid scene.
#pragma once

#include <cstdint>
#include <optional>

#include "scene/scene.h"

namespace eclair {

struct SceneOverrides {
    // Each overrides the scene key named, where set.
    std::optional<int> width;             // image.width
    std::optional<int> height;            // image.height
    std::optional<int> maxDepth;          // render.max_depth
    std::optional<bool> shadows;          // render.shadows
    std::optional<AaMode> aaMode;         // render.aa.mode
    std::optional<int> spp;               // render.aa.spp
    std::optional<double> threshold;      // render.aa.threshold
    std::optional<int> baseSpp;           // render.aa.base_spp
    std::optional<int> maxSpp;            // render.aa.max_spp
    std::optional<int> sweepUps;          // render.aa.sweep_ups
    std::optional<std::uint32_t> seed;    // render.aa.seed

    // Sets every antialiasing field to `aa`'s.
    void setAntialiasing(const Antialiasing& aa);
};

// Applies what `overrides` sets, then sceneProblem: throws SceneError "<scene's file> with the
// overrides: <key>: <problem>" (e.g. "a.json with the overrides: image.width: must be in
// [1, 16384] (got 0)").
void applyOverrides(Scene& scene, const SceneOverrides& overrides);

// `scene` with the overrides applied (the same checks).
Scene withOverrides(Scene scene, const SceneOverrides& overrides);

}  // namespace eclair
