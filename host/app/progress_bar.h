// progress_bar.h — a render's progress on stderr: on a terminal one line redrawn a few times per
// second (bar, percentage, rays/s, time left), elsewhere a plain line every 5 s.
#pragma once

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

#include "scene/render_progress.h"

namespace eclair {

class ProgressBar {
public:
    using Clock = std::chrono::steady_clock;

    // `terminal`: redraw one line in place; else print a line per interval.
    ProgressBar(std::FILE* out, bool terminal, double intervalSeconds);

    // For stderr: a terminal when isatty says so; 0.25 s there, 5 s elsewhere, unless
    // $ECLAIR_PROGRESS_INTERVAL gives the seconds (for tests and logs).
    static ProgressBar forStderr();

    // Shows `p` when the interval has passed since the last line (the first: since the first
    // report, so a slow set-up prints no line of its own).
    void update(const RenderProgress& p);
    // Ends the display: clears the bar's line on a terminal.
    void finish();

    RenderProgressCallback callback() {
        return [this](const RenderProgress& p) { update(p); };
    }

    // "42.0%, 3.10 Mrays/s, 6 s left" (and ", adaptive pass 2 of 4" with several passes).
    static std::string describe(const RenderProgress& p, double raysPerSecond, std::optional<double> secondsLeft);

private:
    std::FILE* out_;
    bool terminal_;
    double interval_;
    Clock::time_point start_;
    Clock::time_point lastShown_;
    bool drawn_ = false;
    // The first report: rates and time left are measured from it, so that set-up before the
    // first tile does not count.
    std::optional<Clock::time_point> firstTime_;
    double firstFraction_ = 0.0;
    std::uint64_t firstRays_ = 0;
};

}  // namespace eclair
