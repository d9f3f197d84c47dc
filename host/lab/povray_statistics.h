// povray_statistics.h — POV-Ray 3.7's render statistics (`+GS`), read from its console text, and
// a run of `povray` on a .pov file that collects them (`eclair-lab bench-counts`).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace eclair {

struct PovrayStatistics {
    std::uint64_t rays = 0;             // "Rays:": camera, reflected and refracted rays
    std::uint64_t shadowRayTests = 0;   // "Shadow Ray Tests:"
    std::uint64_t shadowCacheHits = 0;  // "Shadow Cache Hits:"
    std::map<std::string, std::uint64_t> shapeTests;  // "Ray->Shape Intersection" rows: name -> tests
    double traceSeconds = 0.0;          // "Trace Time: ... (S seconds)"
};

// The statistics in `text`, or nullopt when it has no "Render Statistics" block.
std::optional<PovrayStatistics> parsePovrayStatistics(const std::string& text);

// Runs `povray +I<pov> +W<width> +H<height> +WT2 -A +GS -D` into a scratch folder and parses its
// statistics. Returns nullopt and sets `why` when povray is not on PATH or printed no statistics.
std::optional<PovrayStatistics> runPovray(const std::string& pov, int width, int height, std::string& why);

}  // namespace eclair
