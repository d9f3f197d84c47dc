// image_file.h — what one output file holds besides the beauty image: text metadata (PNG tEXt
// chunks, EXR string attributes) and extra named layers (AOVs: EXR layers, or one file per layer
// for formats without layers). The writers in host/io take it; the renderers fill it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/image.h"

namespace eclair {

// Ordered key/value text pairs, e.g. {"eclair.version", "0.4.0"}; keys are unique.
struct ImageMetadata {
    std::vector<std::pair<std::string, std::string>> entries;

    void set(const std::string& key, std::string value) {
        for (auto& [k, v] : entries) {
            if (k == key) {
                v = std::move(value);
                return;
            }
        }
        entries.emplace_back(key, std::move(value));
    }
    std::optional<std::string> get(const std::string& key) const {
        for (const auto& [k, v] : entries) {
            if (k == key) return v;
        }
        return std::nullopt;
    }
};

// One extra layer of `channels` (1 or 3) floats per pixel, the beauty image's size and row order.
// Channel names follow EXR: a 3-channel layer "normal" is written as normal.R, normal.G, normal.B.
struct ImageLayer {
    std::string name;
    int channels = 3;
    std::vector<float> values;  // width * height * channels, row-major, top row first
};

struct ImageFile {
    Image beauty;
    std::vector<ImageLayer> layers;
    ImageMetadata metadata;
};

}  // namespace eclair
