// best_of.h — the benchmarks' timing rule: render N times, keep the fastest (the least disturbed
// by other work on a shared machine).
#pragma once

#include <utility>

#include "scene/render_result.h"

namespace eclair {

template <typename Render>
RenderResult bestOf(int repeat, Render render) {
    RenderResult best = render();
    for (int i = 1; i < repeat; ++i) {
        RenderResult r = render();
        if (r.renderSeconds < best.renderSeconds) best = std::move(r);
    }
    return best;
}

}  // namespace eclair
