// bench.h — `eclair-lab bench`: renders scenes on the Vulkan backend (specialised to the scene and
// with every feature compiled in) and on the CPU reference, and prints time, Mrays/s and the
// GPU-vs-CPU image error side by side, measured in one run.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_overrides.h"

namespace eclair {

struct BenchOptions {
    std::vector<std::string> scenes;
    SceneOverrides overrides;  // --width, --height
    int repeat = 3;          // best of N for each timing
    std::string device;
    unsigned threads = 0;
};

int runBench(const BenchOptions& options);

}  // namespace eclair
