// bench_startup.h — `eclair-lab bench-startup`: what a small render spends before its first ray
// (issue 13, target 3): loading the scene file, building the BVH on one thread and on all, and
// the Vulkan setup with the pipeline cache off and warm. Each timing is repeated, the repeats
// alternated between the variants compared, and printed as min / median / max.
#pragma once

#include <string>

namespace eclair {

struct StartupBenchOptions {
    std::string scene;
    int repeat = 5;
    std::string device;
};

int runStartupBench(const StartupBenchOptions& options);

}  // namespace eclair
