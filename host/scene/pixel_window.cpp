#include "scene/pixel_window.h"

#include <algorithm>
#include <charconv>
#include <vector>

#include "scene/errors.h"

namespace eclair {

PixelWindow wholeImage(int width, int height) { return {0, 0, width, height}; }

bool isWholeImage(const PixelWindow& w, int width, int height) { return w == wholeImage(width, height); }

PixelWindow parseCropWindow(const std::string& text, int width, int height, const std::string& flag) {
    auto fail = [&](const std::string& problem) {
        return SceneError(flag + " " + escapeControlBytes(text) + ": " + problem);
    };
    std::vector<int> values;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        int v = 0;
        const char* first = text.data() + start;
        const char* last = text.data() + comma;
        const auto [end, error] = std::from_chars(first, last, v);
        if (first == last || error != std::errc() || end != last) {
            throw fail("expected four integers x0,y0,x1,y1 (pixel bounds, x1 and y1 excluded)");
        }
        values.push_back(v);
        if (comma == text.size()) break;
        start = comma + 1;
    }
    if (values.size() != 4) throw fail("expected four integers x0,y0,x1,y1 (got " + std::to_string(values.size()) + ")");
    const PixelWindow w{values[0], values[1], values[2], values[3]};
    const std::string size = std::to_string(width) + " x " + std::to_string(height);
    if (w.x0 < 0 || w.y0 < 0) throw fail("x0 and y0 must be >= 0");
    if (w.x0 >= w.x1 || w.y0 >= w.y1) throw fail("the window is empty: need x0 < x1 and y0 < y1");
    if (w.x1 > width || w.y1 > height) throw fail("the window leaves the " + size + " image");
    return w;
}

PixelWindow tilePieceWindow(int k, int n, int width, int height, const std::string& flag) {
    const std::string piece = flag + " " + std::to_string(k) + "/" + std::to_string(n) + ": ";
    if (n < 1 || k < 1 || k > n) throw SceneError(piece + "piece K of N needs 1 <= K <= N");
    if (n > height) {
        throw SceneError(piece + "N row bands need at least N rows (the image has " + std::to_string(height) + ")");
    }
    auto row = [&](int i) { return int((long long)(i) * height / n); };
    return {0, row(k - 1), width, row(k)};
}

std::string formatWindow(const PixelWindow& w) {
    return std::to_string(w.x0) + "," + std::to_string(w.y0) + "," + std::to_string(w.x1) + "," + std::to_string(w.y1);
}

PixelWindow grownWindow(const PixelWindow& w, int margin, int width, int height) {
    return {std::max(0, w.x0 - margin), std::max(0, w.y0 - margin), std::min(width, w.x1 + margin),
            std::min(height, w.y1 + margin)};
}

int adaptiveHalo(const Antialiasing& aa) {
    if (aa.mode != AaMode::Adaptive) return 0;
    return adaptiveLevels(aa) + (aa.denseBlocks ? kDenseBlock : 0);
}

}  // namespace eclair
