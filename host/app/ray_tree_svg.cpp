#include <algorithm>
#include <cstdio>
#include <vector>

#include <glm/common.hpp>

#include "app/ray_tree_text.h"

namespace eclair {
namespace {

constexpr double kBoxWidth = 230.0, kBoxHeight = 92.0, kColumnGap = 30.0, kRowGap = 70.0, kMargin = 20.0;

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, format, a, b, c);
    return buffer;
}

std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '&': out += "&amp;"; break;
        case '\'': out += "&apos;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string colour(const Vec3& v) { return fmt("(%.3g, %.3g, %.3g)", v.x, v.y, v.z); }

// Leaves are placed left to right; a parent sits above the middle of its children.
struct Placed {
    const RayNode* node;
    double x, y;
    int parent;  // index into the placed nodes, -1 for the root
};

double place(const RayNode& node, int parent, double& nextLeafX, std::vector<Placed>& out) {
    const int self = int(out.size());
    out.push_back({&node, 0.0, kMargin + node.depth * (kBoxHeight + kRowGap), parent});
    double x;
    if (node.children.empty()) {
        x = nextLeafX;
        nextLeafX += kBoxWidth + kColumnGap;
    } else {
        double first = 0.0, last = 0.0;
        for (std::size_t i = 0; i < node.children.size(); ++i) {
            const double cx = place(node.children[i], self, nextLeafX, out);
            if (i == 0) first = cx;
            last = cx;
        }
        x = 0.5 * (first + last);
    }
    out[std::size_t(self)].x = x;
    return x;
}

std::vector<std::string> boxLines(const RayNode& node) {
    std::vector<std::string> lines;
    lines.push_back(std::string(rayNodeKindName(node.kind)) + ", depth " + std::to_string(node.depth) +
                    fmt(", w %.3g", node.weight));
    if (node.cut != RayCut::None) {
        lines.push_back(std::string("cut: ") + rayCutName(node.cut));
        return lines;
    }
    if (!node.hit) {
        lines.push_back("miss: background");
        lines.push_back("I " + colour(node.intensity));
        return lines;
    }
    lines.push_back(node.primitive + " " + std::to_string(node.index) + " '" + node.material + "'");
    lines.push_back("local " + colour(node.local));
    lines.push_back(fmt("kt %.3g, mirror %.3g, refr %.3g", node.kt, node.mirrorFactor, node.refractFactor));
    lines.push_back("I " + colour(node.intensity));
    return lines;
}

}  // namespace

std::string rayTreeSvg(const ExplainedSample& sample) {
    std::vector<Placed> placed;
    double nextLeafX = kMargin;
    place(sample.root, -1, nextLeafX, placed);
    double width = nextLeafX - kColumnGap + kMargin, height = 0.0;
    for (const Placed& p : placed) height = std::max(height, p.y + kBoxHeight + kMargin);

    std::string svg = fmt("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" ", width, height + 24.0) +
                      fmt("viewBox=\"0 0 %.0f %.0f\" font-family=\"monospace\" font-size=\"11\">\n", width, height + 24.0);
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg += fmt("<text x=\"%.0f\" y=\"%.0f\">", kMargin, height + 10.0) + "pixel (" + std::to_string(sample.x) + ", " +
           std::to_string(sample.y) + ") intensity " + colour(sample.root.intensity) + "</text>\n";
    for (const Placed& p : placed) {  // edges first, under the boxes
        if (p.parent < 0) continue;
        const Placed& q = placed[std::size_t(p.parent)];
        const double x1 = q.x + 0.5 * kBoxWidth, y1 = q.y + kBoxHeight, x2 = p.x + 0.5 * kBoxWidth, y2 = p.y;
        const bool cut = p.node->cut != RayCut::None;
        svg += fmt("<line x1=\"%.1f\" y1=\"%.1f\" ", x1, y1) + fmt("x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"", x2, y2) +
               (cut ? " stroke-dasharray=\"4 3\"" : "") + "/>\n";
        svg += fmt("<text x=\"%.1f\" y=\"%.1f\" fill=\"#444\">", 0.5 * (x1 + x2) + 4.0, 0.5 * (y1 + y2)) +
               escaped(std::string(rayNodeKindName(p.node->kind)) + fmt(" %.3g", p.node->weight)) + "</text>\n";
    }
    for (const Placed& p : placed) {
        const bool cut = p.node->cut != RayCut::None;
        const Vec3 c = glm::clamp(p.node->intensity, Vec3(0.0), Vec3(1.0));
        svg += fmt("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.0f\" ", p.x, p.y, kBoxWidth) +
               fmt("height=\"%.0f\" rx=\"6\" fill=\"", kBoxHeight) + (cut ? "#eeeeee" : "#fffdf4") +
               "\" stroke=\"black\"" + (cut ? " stroke-dasharray=\"4 3\"" : "") + "/>\n";
        svg += fmt("<rect x=\"%.1f\" y=\"%.1f\" width=\"14\" height=\"14\" ", p.x + kBoxWidth - 20.0, p.y + 6.0) +
               fmt("fill=\"rgb(%.0f,%.0f,%.0f)\" stroke=\"black\"/>\n", 255.0 * c.x, 255.0 * c.y, 255.0 * c.z);
        const std::vector<std::string> lines = boxLines(*p.node);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            svg += fmt("<text x=\"%.1f\" y=\"%.1f\">", p.x + 6.0, p.y + 16.0 + 15.0 * double(i)) + escaped(lines[i]) +
                   "</text>\n";
        }
    }
    svg += "</svg>\n";
    return svg;
}

}  // namespace eclair
