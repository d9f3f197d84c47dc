// render_report.h — what `eclair render` reports of a finished render: the options, the scene
// as rendered, the backend's result, the device and the times, read by the printed summary and
// the JSON statistics alike.
#pragma once

#include <optional>
#include <string>

#include "app/cli_options.h"
#include "scene/render_result.h"
#include "scene/scene.h"

namespace eclair {

struct RenderDevice {
    Backend backend = Backend::Vulkan;
    std::string name;        // RenderResult::device
    std::string type;        // "discrete GPU", ..., "CPU" (Vulkan); "CPU reference"
    std::string apiVersion;  // Vulkan only
    std::string driver;      // Vulkan only
    std::optional<unsigned> threads;  // the CPU reference's; lavapipe's workers (DeviceInfo::workerThreads)
};

struct RenderTimes {
    double load = 0.0;    // reading and checking the scene
    double setup = 0.0;   // RenderResult::setupSeconds
    double render = 0.0;  // RenderResult::renderSeconds
    double write = 0.0;   // encoding and writing the image
    double total = 0.0;   // process work from the start of the command to the image written
};

struct RenderReport {
    const RenderOptions& options;
    const Scene& scene;   // with the overrides applied
    const RenderResult& result;
    RenderDevice device;
    RenderTimes times;
};

}  // namespace eclair
