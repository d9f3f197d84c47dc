// lab_options.h — the command line of `eclair-lab`, the benchmarks and the stability suite:
// `bench`, `bench-scenes`, `bench-gpu`, `bench-startup`, `bench-counts`, `bench-embree`, `bench-spd`, `bench-aa` and `stability`.
#pragma once

#include <optional>

#include "lab/bench.h"
#include "lab/bench_aa.h"
#include "lab/bench_counts.h"
#include "lab/bench_embree.h"
#include "lab/bench_gpu.h"
#include "lab/bench_scenes.h"
#include "lab/bench_spd.h"
#include "lab/bench_startup.h"
#include "lab/stability_suite.h"

namespace eclair {

enum class LabCommand { Bench, SceneBench, GpuBench, StartupBench, CountsBench, EmbreeBench, SpdBench, AaBench, Stability };

struct LabCommandLine {
    LabCommand command = LabCommand::Bench;
    BenchOptions bench;
    SceneBenchOptions sceneBench;
    GpuBenchOptions gpuBench;
    StartupBenchOptions startupBench;
    CountsBenchOptions countsBench;
    EmbreeBenchOptions embreeBench;
    SpdBenchOptions spdBench;
    AaBenchOptions aaBench;
    StabilityOptions stability;
};

// Parses argv. Returns the exit code to end with when parsing already finished the work
// (--help) or failed (usage error, printed to stderr); otherwise fills `out`.
std::optional<int> parseLabCommandLine(int argc, const char* const* argv, LabCommandLine& out);

}  // namespace eclair
