#include "lab/loglog_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/vec2.hpp>

namespace eclair {
namespace {

// 5x7 glyphs, one string of 7 rows of 5 columns ('#' = ink); lower case is drawn as upper case.
struct Glyph {
    char c;
    const char* rows;
};
constexpr Glyph kFont[] = {
    {'0', " ### #   ##  ### # ###  ##   # ### "}, {'1', "  #   ##    #    #    #    #   ### "},
    {'2', " ### #   #    #   #   #   #   #####"}, {'3', "#####   #   #     #     ##   # ### "},
    {'4', "   #   ##  # # #  # #####   #    # "}, {'5', "######    ####     #    ##   # ### "},
    {'6', "  ## #    #    #### #   ##   # ### "}, {'7', "#####    #   #   #   #    #    #   "},
    {'8', " ### #   ##   # ### #   ##   # ### "}, {'9', " ### #   ##   # ####    #   #  ##  "},
    {'A', " ### #   ##   #######   ##   ##   #"}, {'B', "#### #   ##   ##### #   ##   ##### "},
    {'C', " ### #   ##    #    #    #   # ### "}, {'D', "#### #   ##   ##   ##   ##   ##### "},
    {'E', "######    #    #### #    #    #####"}, {'F', "######    #    #### #    #    #    "},
    {'G', " ### #   ##    # ####   ##   # ####"}, {'H', "#   ##   ##   #######   ##   ##   #"},
    {'I', " ###   #    #    #    #    #   ### "}, {'J', "  ###   #    #    #    # #  #  ##  "},
    {'K', "#   ##  # # #  ##   # #  #  # #   #"}, {'L', "#    #    #    #    #    #    #####"},
    {'M', "#   ### ### # ##   ##   ##   ##   #"}, {'N', "#   ##   ###  ## # ##  ###   ##   #"},
    {'O', " ### #   ##   ##   ##   ##   # ### "}, {'P', "#### #   ##   ##### #    #    #    "},
    {'Q', " ### #   ##   ##   ## # ##  #  ## #"}, {'R', "#### #   ##   ##### # #  #  # #   #"},
    {'S', " ####    #     ###     #    #####  "}, {'T', "#####  #    #    #    #    #    #  "},
    {'U', "#   ##   ##   ##   ##   ##   # ### "}, {'V', "#   ##   ##   ##   ##   # # #   #  "},
    {'W', "#   ##   ##   ## # ## # ## # # # # "}, {'X', "#   ##   # # #   #   # # #   ##   #"},
    {'Y', "#   ##   # # #   #    #    #    #  "}, {'Z', "#####    #   #   #   #   #    #####"},
    {'.', "                              ##   "}, {'-', "               ###                 "},
    {'+', "       #    #  #####  #    #       "}, {'/', "    #    #   #   #   #   #    #    "},
    {'(', "   #   #   #    #    #     #     # "}, {')', " #     #     #    #    #   #   #   "},
    {'=', "          #####     #####          "}, {',', "                         ##   #  # "},
    {'%', "##   ##  #   #   #   #   #  ##   ##"}, {':', "      ##   ##         ##   ##      "},
    {'^', "  #   # # #   #                    "}, {'x', "     #   # # #   #   # # #   #     "},
};

const char* glyphFor(char c) {
    if (c >= 'a' && c <= 'z' && c != 'x') c = char(c - 'a' + 'A');
    for (const Glyph& g : kFont) {
        if (g.c == c) return g.rows;
    }
    return nullptr;
}

glm::vec3 toLinear(glm::vec3 srgb) {
    auto f = [](float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); };
    return {f(srgb.x), f(srgb.y), f(srgb.z)};
}

struct Canvas {
    Image& image;
    void dot(int x, int y, glm::vec3 c) {
        if (x >= 0 && y >= 0 && x < image.width && y < image.height) image.at(x, y) = c;
    }
    void text(int x, int y, const std::string& s, glm::vec3 c) {
        for (char ch : s) {
            if (const char* rows = glyphFor(ch)) {
                for (int r = 0; r < 7; ++r) {
                    for (int k = 0; k < 5; ++k) {
                        if (rows[r * 5 + k] == '#') dot(x + k, y + r, c);
                    }
                }
            }
            x += 6;
        }
    }
    void verticalText(int x, int y, const std::string& s, glm::vec3 c) {  // bottom to top
        for (char ch : s) {
            if (const char* rows = glyphFor(ch)) {
                for (int r = 0; r < 7; ++r) {
                    for (int k = 0; k < 5; ++k) {
                        if (rows[r * 5 + k] == '#') dot(x + r, y - k, c);
                    }
                }
            }
            y -= 6;
        }
    }
    void line(glm::dvec2 a, glm::dvec2 b, glm::vec3 c, int thickness = 1) {
        const int steps = int(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y))) + 1;
        for (int i = 0; i <= steps; ++i) {
            glm::dvec2 p = a + (b - a) * (double(i) / steps);
            for (int dy = 0; dy < thickness; ++dy) {
                for (int dx = 0; dx < thickness; ++dx) dot(int(std::lround(p.x)) + dx, int(std::lround(p.y)) + dy, c);
            }
        }
    }
};

std::string decadeLabel(int e) {
    if (e >= 0 && e <= 5) return std::to_string(int(std::pow(10.0, e) + 0.5));
    return "1E" + std::to_string(e);
}

}  // namespace

Image plotLogLog(const std::vector<PlotPanel>& panels, int panelWidth, int height) {
    Image image(panelWidth * int(panels.size()), height);
    for (glm::vec3& p : image.pixels) p = glm::vec3(1.0f);
    Canvas canvas{image};
    const glm::vec3 ink = toLinear({0.1f, 0.1f, 0.1f}), grid = toLinear({0.85f, 0.85f, 0.85f});
    for (std::size_t n = 0; n < panels.size(); ++n) {
        const PlotPanel& panel = panels[n];
        const int ox = int(n) * panelWidth;
        const int left = ox + 62, right = ox + panelWidth - 16, top = 28, bottom = height - 44;
        double xmin = std::numeric_limits<double>::max(), xmax = 0, ymin = xmin, ymax = 0;
        for (const PlotSeries& s : panel.series) {
            for (glm::dvec2 p : s.points) {
                if (!(p.x > 0 && p.y > 0)) continue;
                xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
                ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
            }
        }
        if (!(xmax > 0)) continue;
        const int ex0 = int(std::floor(std::log10(xmin))), ex1 = int(std::ceil(std::log10(xmax)));
        const int ey0 = int(std::floor(std::log10(ymin))), ey1 = int(std::ceil(std::log10(ymax)));
        const double lx0 = ex0, lx1 = std::max(ex1, ex0 + 1), ly0 = ey0, ly1 = std::max(ey1, ey0 + 1);
        auto map = [&](glm::dvec2 p) {
            return glm::dvec2(left + (std::log10(p.x) - lx0) / (lx1 - lx0) * (right - left),
                              bottom - (std::log10(p.y) - ly0) / (ly1 - ly0) * (bottom - top));
        };
        for (int e = int(lx0); e <= int(lx1); ++e) {
            double x = left + (e - lx0) / (lx1 - lx0) * (right - left);
            canvas.line({x, double(top)}, {x, double(bottom)}, grid);
            std::string label = decadeLabel(e);
            canvas.text(int(x) - 3 * int(label.size()), bottom + 6, label, ink);
        }
        for (int e = int(ly0); e <= int(ly1); ++e) {
            double y = bottom - (e - ly0) / (ly1 - ly0) * (bottom - top);
            canvas.line({double(left), y}, {double(right), y}, grid);
            std::string label = decadeLabel(e);
            canvas.text(left - 6 - 6 * int(label.size()), int(y) - 3, label, ink);
        }
        canvas.line({double(left), double(top)}, {double(left), double(bottom)}, ink);
        canvas.line({double(left), double(bottom)}, {double(right), double(bottom)}, ink);
        canvas.text(left, 10, panel.title, ink);
        canvas.text((left + right) / 2 - 3 * int(panel.xLabel.size()), height - 18, panel.xLabel, ink);
        canvas.verticalText(ox + 6, (top + bottom) / 2 + 3 * int(panel.yLabel.size()), panel.yLabel, ink);
        int legendY = top + 6;
        std::size_t longest = 0;
        for (const PlotSeries& s : panel.series) longest = std::max(longest, s.name.size());
        const int legendX = right - 8 - 6 * int(longest) - 26;  // 6-pixel glyphs, a 20-pixel swatch
        for (const PlotSeries& s : panel.series) {
            const glm::vec3 c = toLinear(s.colour);
            for (std::size_t i = 0; i + 1 < s.points.size(); ++i) canvas.line(map(s.points[i]), map(s.points[i + 1]), c, 2);
            for (glm::dvec2 p : s.points) {
                glm::dvec2 q = map(p);
                for (int dy = -2; dy <= 2; ++dy) {
                    for (int dx = -2; dx <= 2; ++dx) canvas.dot(int(q.x) + dx, int(q.y) + dy, c);
                }
            }
            canvas.line({double(legendX), double(legendY + 3)}, {double(legendX + 20), double(legendY + 3)}, c, 2);
            canvas.text(legendX + 26, legendY, s.name, ink);
            legendY += 11;
        }
    }
    return image;
}

}  // namespace eclair
