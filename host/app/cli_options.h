// cli_options.h — eclair's command line: `eclair render SCENE [options]`, `eclair compare A B`,
// `eclair merge PIECES... -o OUT` and `eclair devices`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/merge_command.h"
#include "scene/render_layers.h"
#include "scene/render_result.h"
#include "scene/scene_overrides.h"

namespace eclair {

struct RenderOptions {
    std::string scenePath;
    std::string outputPath;            // default: <scene stem>.png in the current folder
    std::optional<int> bitDepth;       // --bit-depth: PNG 8 or 16, EXR 16 (half) or 32 (float)
    double exposure = 0.0;             // --exposure EV: the image times 2^EV before the transfer
    std::optional<Transfer> transfer;  // --transfer (PNG); default: the scene's image.transfer
    Backend backend = Backend::Vulkan;
    std::string device;                // "" = automatic choice
    SceneOverrides overrides;          // --width ... --no-shadows, --aa ... --sweep-ups, --seed
    std::optional<double> scale;       // --scale: width and height times this, rounded
    unsigned threads = 0;              // CPU backend; 0 = all hardware threads
    unsigned tileSize = 0;             // Vulkan backend: pixels per tile side, one submit each; 0 = automatic
    std::string crop;                  // --crop x0,y0,x1,y1: render only these pixels; "" = all
    int pieceIndex = 0, pieceCount = 0; // --tile K/N: render row band K (1-based) of N; 0 = all
    std::vector<std::string> devices;  // --devices 0,1,...: one VkDevice each (a device may repeat); empty = --device
    std::string resumeDir;             // --resume DIR: checkpoint bands there, load those done; "" = none
    bool stats = false;                // print BVH and ray statistics
    std::string statsJsonPath;         // write the statistics as JSON here ("-": stdout); "" = none
    bool validation = false;           // Vulkan validation layer; any message is an error
    bool quiet = false;                // no progress, header or summary
    std::vector<RenderLayer> layers;   // --aov: extra layers written beside the image
};

struct CompareOptions {
    std::string testedPath;            // A
    std::string referencePath;         // B
    std::string diffPath;              // heat map of |A - B|; "" = none
    std::optional<double> maxRmse;     // exit status 1 when the RMSE is above it
    bool asStored = false;             // --as-stored: compare stored values whatever the transfers
};

struct ExplainOptions {
    std::string scenePath;
    int x = 0, y = 0;                  // --pixel X,Y
    std::optional<int> sample;         // --sample K: that sample's position, else the pixel centre
    SceneOverrides overrides;          // --max-depth, --no-shadows, --aa, --spp, --seed
    bool json = false;                 // JSON instead of text
    std::string svgPath;               // also draw the tree here; "" = no drawing
    // --backend: cpu shows the CPU reference only; vulkan requires the GPU's values; unset: the
    // GPU's values beside the CPU's where a Vulkan device is present.
    std::optional<Backend> backend;
};

enum class Command { Render, Compare, Merge, Devices, Explain };

struct CommandLine {
    Command command = Command::Render;
    RenderOptions render;
    CompareOptions compare;
    MergeOptions merge;
    ExplainOptions explain;
};

// Parses argv. Returns the exit code to end with when parsing already finished the work
// (--help, --version) or failed (usage error, printed to stderr: status 1); otherwise fills
// `out`. Sampling flags imply their mode (--spp: uniform; --threshold, --base-spp, --max-spp,
// --sweep-ups: adaptive) and contradictions are refused, as are device flags with --backend cpu
// and --threads with vulkan: never ignored.
std::optional<int> parseCommandLine(int argc, const char* const* argv, CommandLine& out);

// The width or height `size` times --scale: rounded to the nearest integer (halves away from
// zero), at least 1.
int scaledSize(int size, double scale);

}  // namespace eclair
