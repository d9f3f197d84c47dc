// bench_aa.h — `eclair-lab bench-aa`: what each antialiasing mode buys, measured against a
// ground-truth reference (docs/antialiasing.md). Writes a CSV, a Markdown table and, per scene,
// a PNG of error against time and against rays (log-log, one curve per mode).
#pragma once

#include <string>
#include <vector>

namespace eclair {

struct AaBenchOptions {
    std::vector<std::string> scenes;
    int width = 160;
    int height = 120;
    int referenceSpp = 256;             // per reference render; the reference is two of them
    std::string cacheDir;               // references are cached here; "" = <outDir>/cache
    std::string outDir = "aa-report";
    int repeat = 2;                     // best of N for each timing
    std::string device;
    // Adaptive settings to sweep instead of the default ones, each "BASE:INVERSE:MAX[:SWEEP[:DENSE[:LANES[:STEP[:THIN]]]]]"
    // (base_spp, 1 / threshold, max_spp, sweep_ups, dense blocks 1 or 0, the refinement's sample
    // lanes per pixel, GpuRenderOptions::sampleLanes, stepped refinement 1 or 0), e.g. "2:32:32:2";
    // empty: the default sweep.
    std::vector<std::string> adaptive;
    std::vector<int> uniform{1, 4, 16, 64};  // uniform spp measured (16 is always among them)
    std::string povrayDir;  // POV-Ray's curve for each scene with a <stem>.pov here; "" = none
};

int runAaBench(const AaBenchOptions& options);

}  // namespace eclair
