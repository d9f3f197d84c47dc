// bench_counts.h — `eclair-lab bench-counts` (issue 13, target 1): per ray class (camera,
// shadow, secondary) the BVH nodes fetched and the primitive tests by kind per ray, counted by
// the shader (GpuRenderOptions::countNodes), beside POV-Ray 3.7's `+GS` statistics for the same
// scene where POVDIR/<name>.pov exists and povray is on PATH.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_overrides.h"

namespace eclair {

struct CountsBenchOptions {
    std::vector<std::string> scenes;
    SceneOverrides overrides;  // --width, --height
    std::string povDir = "../shared/scenes/spd/pov";
    std::string device;
};

int runCountsBench(const CountsBenchOptions& options);

}  // namespace eclair
