// bench_scenes.h — `eclair-lab bench-scenes`: the acceleration benchmark. Renders each scene on the
// Vulkan backend and on the CPU reference (optionally also with camera rays only) and prints one
// Markdown table: primitives, BVH build ms, render ms, Mrays/s by ray kind, and the GPU-vs-CPU
// image error, with the machine and the device.
#pragma once

#include <string>
#include <vector>

#include "scene/image.h"
#include "scene/render_result.h"
#include "scene/scene_overrides.h"

namespace eclair {

struct SceneBenchOptions {
    std::vector<std::string> scenes;
    SceneOverrides overrides;  // --width, --height
    int repeat = 3;            // best of N renders for each timing
    bool cameraOnly = false;   // also a row with max depth 0 and no shadow rays
    bool cpu = true;           // also run the CPU reference
    std::string device;
    unsigned threads = 0;
};

int runSceneBench(const SceneBenchOptions& options);

// "AMD EPYC 7B13, 2 hardware threads" from /proc/cpuinfo (or what is known).
std::string describeMachine();

// "0.123 % > 1/255, max 0.045": the share of pixels of `tested` off by more than 1/255 from
// `reference` in linear float, and the largest difference (the benchmarks' GPU-vs-CPU column).
std::string errorAgainstReference(const Image& tested, const Image& reference);

// "63.1/12.7/16.3/3.6": each adaptive level's refinement time in ms (RenderResult::
// adaptiveLevelSeconds); "" where the device did not time them.
std::string levelMilliseconds(const RenderResult& result);

// "Machine: ...\nVulkan device: name (driver)\n": the first lines of every benchmark table.
std::string describeMachineAndDevice(const std::string& deviceName, const std::string& driver);

}  // namespace eclair
