// main.cpp — eclair's entry point: parse the command line and run `render`, `compare`, `merge`,
// `explain` or `devices`. Errors map to exit codes: 1 bad input (scene, command line, images to compare, or
// an RMSE above --max-rmse), 2 Vulkan failure, 3 unsupported request, 4 internal error.
#include <exception>
#include <iostream>

#include "app/cli_options.h"
#include "app/compare_command.h"
#include "app/merge_command.h"
#include "app/explain_command.h"
#include "app/render_command.h"
#include "scene/errors.h"
#include "vulkan/lavapipe_threads.h"
#include "vulkan/vulkan_context.h"

namespace eclair {
namespace {

int listDevices() {
    auto devices = VulkanContext::listDevices();
    std::cout << "Vulkan devices (index for --device):\n";
    for (const DeviceInfo& d : devices) {
        std::cout << "  " << d.index << ": " << d.name << "\n"
                  << "     type " << d.typeName() << ", Vulkan " << d.apiVersionString()
                  << ", driver " << d.driver << "\n"
                  << "     uuid " << d.uuidString() << (d.compute ? "" : ", no compute queue") << "\n";
        if (d.workerThreads) std::cout << "     " << *d.workerThreads << " worker threads (LP_NUM_THREADS)\n";
    }
    std::size_t chosen = chooseDevice(devices, "");
    std::cout << "Default device: " << chosen << " (" << devices[chosen].name << ")\n";
    return 0;
}

}  // namespace
}  // namespace eclair

int main(int argc, char** argv) {
    using namespace eclair;
    chooseLavapipeThreads();  // before any thread starts: setenv is not safe beside one (lavapipe_threads.h)
    try {
        CommandLine cli;
        if (auto exitCode = parseCommandLine(argc, argv, cli)) return *exitCode;
        switch (cli.command) {
            case Command::Devices: return listDevices();
            case Command::Compare: return runCompare(cli.compare);
            case Command::Merge: return runMerge(cli.merge);
            case Command::Explain: return runExplain(cli.explain);
            case Command::Render: return runRender(cli.render);
        }
        return 4;
    } catch (const std::exception& e) {
        return reportError("eclair", e);
    }
}
