#include "lab/povray_statistics.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include <sys/wait.h>

#include "lab/timed_process.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

// The number after `label` on `line`, when the line holds it.
std::optional<std::uint64_t> countAfter(const std::string& line, const std::string& label) {
    const std::size_t at = line.find(label);
    if (at == std::string::npos) return std::nullopt;
    std::istringstream in(line.substr(at + label.size()));
    std::uint64_t n = 0;
    if (!(in >> n)) return std::nullopt;
    return n;
}

// "Name words   TESTS   SUCCEEDED   PERCENT": the name and TESTS, or nullopt.
std::optional<std::pair<std::string, std::uint64_t>> shapeRow(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    if (words.size() < 4) return std::nullopt;
    char* end = nullptr;
    const std::string& tests = words[words.size() - 3];
    const std::uint64_t n = std::strtoull(tests.c_str(), &end, 10);
    if (end == tests.c_str() || *end != '\0') return std::nullopt;
    std::string name = words[0];
    for (std::size_t i = 1; i + 3 < words.size(); ++i) name += " " + words[i];
    return std::pair{name, n};
}

// `text` in single quotes for /bin/sh.
std::string shellQuoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

std::optional<PovrayStatistics> parsePovrayStatistics(const std::string& text) {
    const std::size_t start = text.find("Render Statistics");
    if (start == std::string::npos) return std::nullopt;
    PovrayStatistics s;
    std::istringstream in(text.substr(start));
    bool inShapes = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("Ray->Shape Intersection", 0) == 0) {
            inShapes = true;
            std::getline(in, line);  // the dashes under the heading
            continue;
        }
        if (inShapes) {
            if (line.rfind("---", 0) == 0) {
                inShapes = false;
            } else if (auto row = shapeRow(line)) {
                s.shapeTests[row->first] = row->second;
            }
            continue;
        }
        if (line.rfind("Rays:", 0) == 0) s.rays = countAfter(line, "Rays:").value_or(0);
        if (auto n = countAfter(line, "Shadow Ray Tests:")) s.shadowRayTests = *n;
        if (auto n = countAfter(line, "Shadow Cache Hits:")) s.shadowCacheHits = *n;
        const std::size_t trace = line.find("Trace Time:");
        if (trace != std::string::npos) {
            const std::size_t open = line.find('(', trace);
            if (open != std::string::npos) s.traceSeconds = std::strtod(line.c_str() + open + 1, nullptr);
        }
    }
    return s;
}

std::optional<PovrayStatistics> runPovray(const std::string& pov, int width, int height, std::string& why) {
    if (!programOnPath("povray")) {
        why = "povray is not on PATH (Debian package povray)";
        return std::nullopt;
    }
    std::array<char, 32> pattern{};
    std::snprintf(pattern.data(), pattern.size(), "/tmp/eclair-povray-XXXXXX");
    if (!mkdtemp(pattern.data())) {
        why = "could not make a scratch folder under /tmp";
        return std::nullopt;
    }
    const fs::path scratch = pattern.data();
    const std::string command = "cd " + shellQuoted(scratch.string()) + " && povray " +
                                shellQuoted("+I" + fs::absolute(pov).string()) + " +Oimage.png +W" +
                                std::to_string(width) + " +H" + std::to_string(height) + " +WT2 -A +GS -D 2>&1";
    std::string text;
    if (FILE* out = popen(command.c_str(), "r")) {
        std::array<char, 4096> buffer{};
        while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), out)) text.append(buffer.data(), n);
        const int status = pclose(out);
        if (status != 0) why = "povray exited with status " + std::to_string(WEXITSTATUS(status));
    } else {
        why = "could not start povray";
    }
    std::error_code ec;
    fs::remove_all(scratch, ec);
    if (!why.empty()) return std::nullopt;
    auto stats = parsePovrayStatistics(text);
    if (!stats) why = "povray printed no render statistics";
    return stats;
}

}  // namespace eclair
