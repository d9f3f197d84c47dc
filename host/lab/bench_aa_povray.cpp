#include "lab/bench_aa_povray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/image_reader.h"
#include "io/text_file.h"
#include "lab/povray_statistics.h"
#include "scene/errors.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

// Runs povray with `options` on `pov`, writing a 16-bit PNG to `image`, its console text to
// `log`; returns POV-Ray's trace time, or < 0 with `why` set.
double renderPov(const std::string& pov, int width, int height, const std::vector<std::string>& options,
                 const fs::path& image, const fs::path& log, std::string& why) {
    std::vector<std::string> args{"povray", "+I" + fs::absolute(pov).string(), "+O" + image.string(),
                                  "+W" + std::to_string(width), "+H" + std::to_string(height), "+FN16", "+WT2", "-D",
                                  "+GS", "File_Gamma=1.0"};
    args.insert(args.end(), options.begin(), options.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t child = fork();
    if (child < 0) {
        why = "could not start povray (fork failed)";
        return -1;
    }
    if (child == 0) {
        const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (out >= 0) {
            dup2(out, 1);
            dup2(out, 2);
        }
        execvp("povray", argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        why = WIFEXITED(status) && WEXITSTATUS(status) == 127 ? "povray is not on PATH (Debian package povray)"
                                                                 : "povray failed on " + pov + " (see " + log.string() + ")";
        return -1;
    }
    const auto stats = parsePovrayStatistics(readTextFile(log.string(), "povray's console text"));
    if (!stats) {
        why = "povray printed no render statistics for " + pov;
        return -1;
    }
    return stats->traceSeconds;
}

}  // namespace

std::vector<PovrayAaPoint> povrayAaCurve(const std::string& pov, int width, int height, const std::string& cacheDir,
                                         std::string& why) {
    fs::create_directories(cacheDir);
    const std::string stem = fs::path(pov).stem().string();
    const std::size_t key = std::hash<std::string>{}(readTextFile(pov, "POV-Ray scene"));
    char name[160];
    std::snprintf(name, sizeof name, "%s-pov-%zx-%dx%d-R9.png", stem.c_str(), key, width, height);
    const fs::path reference = fs::path(cacheDir) / name, log = fs::path(cacheDir) / (stem + "-povray.log");
    if (!fs::exists(reference)) {
        std::fprintf(stderr, "bench-aa: rendering POV-Ray's reference for %s (+AM1 +A0.0 +R9)\n", pov.c_str());
        const fs::path partial = fs::path(cacheDir) / (std::string(name) + ".partial.png");
        if (renderPov(pov, width, height, {"+A0.0", "+AM1", "+R9", "+J1.0"}, partial, log, why) < 0) return {};
        fs::rename(partial, reference);
    }
    const Image truth = readImageFile(reference.string()).beauty;
    std::vector<PovrayAaPoint> points;
    std::vector<std::pair<std::string, std::vector<std::string>>> settings{{"-A", {"-A"}}};
    for (const char* method : {"1", "2"}) {
        for (const char* threshold : {"0.3", "0.1", "0.03"}) {
            settings.push_back({std::string("+AM") + method + " +A" + threshold + " +R3",
                                {std::string("+A") + threshold, std::string("+AM") + method, "+R3"}});
        }
    }
    const fs::path image = fs::path(cacheDir) / (stem + "-povray-test.png");
    for (const auto& [setting, options] : settings) {
        const double seconds = renderPov(pov, width, height, options, image, log, why);
        if (seconds < 0) return {};
        const Image test = readImageFile(image.string()).beauty;
        if (test.width != truth.width || test.height != truth.height) {
            why = "povray wrote a " + std::to_string(test.width) + "x" + std::to_string(test.height) + " image";
            return {};
        }
        PovrayAaPoint p{setting, seconds, 0, 0};
        double sum = 0;
        for (std::size_t i = 0; i < truth.pixels.size(); ++i) {
            for (int c = 0; c < 3; ++c) {
                const double d = double(test.pixels[i][c]) - double(truth.pixels[i][c]);
                sum += d * d;
                p.maxError = std::max(p.maxError, std::abs(d));
            }
        }
        p.rmse = std::sqrt(sum / (3.0 * double(truth.pixels.size())));
        std::fprintf(stderr, "bench-aa: POV-Ray %s %s: %.3f s, RMSE %.3g\n", stem.c_str(), setting.c_str(), seconds, p.rmse);
        points.push_back(p);
    }
    return points;
}

}  // namespace eclair
