// render_summary.h — what `eclair render` prints for people: the header before the render
// ("eclair: scene -> out.png" and the device) and the summary after it.
#pragma once

#include <cstdio>
#include <string>

#include "app/render_report.h"

namespace eclair {

void printHeader(std::FILE* out, const RenderOptions& options, const Scene& scene, const RenderDevice& device);

// Resolution, features, antialiasing, geometry, times, rays and throughput.
void printSummary(std::FILE* out, const RenderReport& report);

// --stats: the BVH and Mrays/s by ray kind.
void printStats(std::FILE* out, const RenderResult& result);

// "uniform, 16 samples per pixel", "adaptive, base 2 spp, ... pixels refined by level: ...".
std::string describeAntialiasing(const Antialiasing& aa, const RenderResult& result);

}  // namespace eclair
