#include "scene/render_layers.h"

#include <algorithm>
#include <array>

#include "scene/errors.h"

namespace eclair {
namespace {

constexpr std::array<const char*, 10> kNames = {"ambient", "diffuse", "specular", "reflection", "refraction",
                                                 "background", "depth", "normal", "albedo", "samples"};

std::string knownNames() {
    std::string s;
    for (const char* n : kNames) {
        if (!s.empty()) s += ',';
        s += n;
    }
    return s;
}

}  // namespace

const char* renderLayerName(RenderLayer layer) { return kNames[std::size_t(layer)]; }

int renderLayerChannels(RenderLayer layer) {
    return layer == RenderLayer::Depth || layer == RenderLayer::Samples ? 1 : 3;
}

std::optional<RenderLayer> renderLayerNamed(const std::string& name) {
    for (std::size_t i = 0; i < kNames.size(); ++i) {
        if (name == kNames[i]) return RenderLayer(i);
    }
    return std::nullopt;
}

std::vector<RenderLayer> parseRenderLayers(const std::string& list) {
    std::vector<RenderLayer> layers;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = list.find(',', start);
        const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        std::optional<RenderLayer> layer = renderLayerNamed(name);
        if (!layer) throw SceneError("--aov: unknown layer '" + name + "' (known: " + knownNames() + ")");
        if (std::find(layers.begin(), layers.end(), *layer) != layers.end()) {
            throw SceneError("--aov: layer '" + name + "' is listed twice");
        }
        layers.push_back(*layer);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return layers;
}

}  // namespace eclair
