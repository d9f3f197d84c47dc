// cli_options.h — the command line: `eclair render SCENE [options]` and `eclair devices`.
#pragma once

#include <optional>
#include <string>

#include "scene/render_result.h"
#include "scene/scene_overrides.h"

namespace eclair {

struct RenderOptions {
    std::string scenePath;
    std::string outputPath;            // default: <scene stem>.png in the current folder
    Backend backend = Backend::Vulkan;
    std::string device;                // "" = automatic choice
    SceneOverrides overrides;          // --width ... --no-shadows, --aa ... --sweep-ups
    unsigned threads = 0;              // CPU backend; 0 = all hardware threads
    unsigned tileSize = 0;             // Vulkan backend: pixels per tile side, one submit each; 0 = automatic
    bool stats = false;                // print BVH and ray statistics
    bool validation = false;           // Vulkan validation layer; any message is an error
    bool quiet = false;
};

enum class Command { Render, Devices };

struct CommandLine {
    Command command = Command::Render;
    RenderOptions render;
};

// Parses argv. Returns the exit code to end with when parsing already finished the work
// (--help) or failed (usage error, printed to stderr); otherwise fills `out`.
std::optional<int> parseCommandLine(int argc, const char* const* argv, CommandLine& out);

}  // namespace eclair
