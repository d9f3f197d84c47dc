// image.h — a linear RGB float image, row 0 at the top.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace eclair {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> pixels;  // width * height, row-major, top row first

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h)) {}

    glm::vec3& at(int x, int y) { return pixels[index(x, y)]; }
    const glm::vec3& at(int x, int y) const { return pixels[index(x, y)]; }

private:
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
    }
};

}  // namespace eclair
