// lab_main.cpp — eclair-lab's entry point: the benchmarks (`bench`, `bench-scenes`, `bench-gpu`, `bench-startup`, `bench-counts`, `bench-embree`, `bench-spd`, `bench-aa`)
// and the stability suite (`stability`), apart from the product binary. Exit codes as eclair's.
#include <exception>

#include "lab/lab_options.h"
#include "scene/errors.h"
#include "vulkan/lavapipe_threads.h"

int main(int argc, char** argv) {
    using namespace eclair;
    chooseLavapipeThreads();  // before any thread starts: setenv is not safe beside one (lavapipe_threads.h)
    try {
        LabCommandLine cli;
        if (auto exitCode = parseLabCommandLine(argc, argv, cli)) return *exitCode;
        switch (cli.command) {
            case LabCommand::Bench: return runBench(cli.bench);
            case LabCommand::SceneBench: return runSceneBench(cli.sceneBench);
            case LabCommand::GpuBench: return runGpuBench(cli.gpuBench);
            case LabCommand::StartupBench: return runStartupBench(cli.startupBench);
            case LabCommand::CountsBench: return runCountsBench(cli.countsBench);
            case LabCommand::EmbreeBench: return runEmbreeBench(cli.embreeBench);
            case LabCommand::SpdBench: return runSpdBench(cli.spdBench);
            case LabCommand::AaBench: return runAaBench(cli.aaBench);
            case LabCommand::Stability: return runStability(cli.stability);
        }
        return 4;
    } catch (const std::exception& e) {
        return reportError("eclair-lab", e);
    }
}
