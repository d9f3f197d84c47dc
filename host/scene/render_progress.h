// render_progress.h — how a backend tells whoever shows a render's progress how far it is, so
// that the backends need not know about terminals: a callback they call from the thread that
// called render(), a few times per second (CPU) or after every tile and adaptive level (Vulkan).
#pragma once

#include <cstdint>
#include <functional>

namespace eclair {

struct RenderProgress {
    // Passes: 1 without adaptive antialiasing; adaptive: the base pass (0) and one per level.
    int pass = 0;
    int passes = 1;
    double passFraction = 0.0;     // of the current pass done, in [0, 1]
    std::uint64_t samples = 0;     // camera rays traced so far, every pass
    std::uint64_t rays = 0;        // rays of every kind traced so far, every pass

    // The render done so far, counting every pass as an equal share (adaptive levels refine an
    // unknown number of pixels, so this is an estimate there).
    double fraction() const { return passes > 0 ? (double(pass) + passFraction) / double(passes) : 0.0; }
};

// Empty: no reports (and no cost).
using RenderProgressCallback = std::function<void(const RenderProgress&)>;

}  // namespace eclair
