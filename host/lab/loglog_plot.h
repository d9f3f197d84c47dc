// loglog_plot.h — a small log-log line chart rendered to an Image (for the antialiasing report's
// PNG): axes with decade ticks, labelled in a built-in 5x7 pixel font, one polyline per series.
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "scene/image.h"

namespace eclair {

struct PlotSeries {
    std::string name;
    glm::vec3 colour;                   // display (sRGB) colour
    std::vector<glm::dvec2> points;     // (x, y), both > 0
};

struct PlotPanel {
    std::string title, xLabel, yLabel;
    std::vector<PlotSeries> series;
};

// Panels side by side, each `panelWidth` x `height` pixels; the image is linear (write as PNG).
Image plotLogLog(const std::vector<PlotPanel>& panels, int panelWidth = 480, int height = 400);

}  // namespace eclair
