#include "app/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <unistd.h>

namespace eclair {
namespace {

constexpr int kBarWidth = 24;

std::string duration(double seconds) {
    char text[32];
    const long s = std::lround(std::max(0.0, seconds));
    if (s < 60) std::snprintf(text, sizeof text, "%ld s", s);
    else if (s < 3600) std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
    else std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    return text;
}

}  // namespace

ProgressBar::ProgressBar(std::FILE* out, bool terminal, double intervalSeconds)
    : out_(out), terminal_(terminal), interval_(intervalSeconds), start_(Clock::now()), lastShown_(start_) {}

ProgressBar ProgressBar::forStderr() {
    const bool terminal = ::isatty(STDERR_FILENO) == 1;
    double interval = terminal ? 0.25 : 5.0;
    if (const char* text = std::getenv("ECLAIR_PROGRESS_INTERVAL")) {
        char* end = nullptr;
        const double seconds = std::strtod(text, &end);
        if (end != text && *end == '\0' && seconds >= 0.0) interval = seconds;
    }
    return ProgressBar(stderr, terminal, interval);
}

std::string ProgressBar::describe(const RenderProgress& p, double raysPerSecond, std::optional<double> secondsLeft) {
    char text[160];
    std::snprintf(text, sizeof text, "%5.1f%%, %.2f Mrays/s", 100.0 * std::clamp(p.fraction(), 0.0, 1.0), raysPerSecond * 1e-6);
    std::string out = text;
    out += secondsLeft ? ", " + duration(*secondsLeft) + " left" : ", time left unknown";
    if (p.passes > 1) out += ", adaptive pass " + std::to_string(p.pass + 1) + " of " + std::to_string(p.passes);
    return out;
}

void ProgressBar::update(const RenderProgress& p) {
    const Clock::time_point now = Clock::now();
    const double fraction = std::clamp(p.fraction(), 0.0, 1.0);
    if (!firstTime_) {
        firstTime_ = now;
        firstFraction_ = fraction;
        firstRays_ = p.rays;
        lastShown_ = now;  // the interval counts from the render's first report, not from set-up
    }
    if (std::chrono::duration<double>(now - lastShown_).count() < interval_) return;
    lastShown_ = now;

    // Rates since the first report when there is a later one, else since the start.
    const bool sinceFirst = fraction > firstFraction_ && now > *firstTime_;
    const double seconds = std::chrono::duration<double>(now - (sinceFirst ? *firstTime_ : start_)).count();
    const double fractionDone = sinceFirst ? fraction - firstFraction_ : fraction;
    const double raysPerSecond = seconds > 0.0 ? double(p.rays - (sinceFirst ? firstRays_ : 0)) / seconds : 0.0;
    std::optional<double> left;
    if (fractionDone > 0.0 && seconds > 0.0) left = seconds * (1.0 - fraction) / fractionDone;

    const std::string line = describe(p, raysPerSecond, left);
    if (terminal_) {
        const int filled = int(std::lround(fraction * kBarWidth));
        std::fprintf(out_, "\r[%s%s] %s\x1b[K", std::string(std::size_t(filled), '#').c_str(),
                     std::string(std::size_t(kBarWidth - filled), '.').c_str(), line.c_str());
        drawn_ = true;
    } else {
        std::fprintf(out_, "eclair: progress %s\n", line.c_str());
    }
    std::fflush(out_);
}

void ProgressBar::finish() {
    if (terminal_ && drawn_) {
        std::fprintf(out_, "\r\x1b[K");
        std::fflush(out_);
    }
    drawn_ = false;
}

}  // namespace eclair
