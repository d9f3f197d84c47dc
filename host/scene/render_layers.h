// render_layers.h — the extra layers (AOVs) a render can write beside the beauty image
// (`--aov`): the lecture's terms, whose per-pixel sum is the beauty image, and the first hit's
// depth, normal and albedo with the samples per pixel.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace eclair {

// Term layers, in the order they add up: the camera ray's own ambient, diffuse and specular
// (weighted by 1 - kt), what its mirror child brought (kr I_refl, also on total internal
// reflection) and its refracted child (kt I_trans), and the background where it missed.
enum class RenderLayer { Ambient, Diffuse, Specular, Reflection, Refraction, Background, Depth, Normal, Albedo, Samples };

inline constexpr int kTermLayerCount = 6;  // Ambient ... Background

const char* renderLayerName(RenderLayer layer);     // "ambient", ..., "samples"
int renderLayerChannels(RenderLayer layer);         // 3, or 1 for depth and samples
inline bool isTermLayer(RenderLayer layer) { return int(layer) < kTermLayerCount; }
std::optional<RenderLayer> renderLayerNamed(const std::string& name);

// One rendered layer: renderLayerChannels(layer) floats per pixel, row-major, top row first.
struct LayerValues {
    RenderLayer layer = RenderLayer::Ambient;
    std::vector<float> values;
};

// "ambient,depth" -> the layers, in the order given, each once. Throws SceneError naming the
// unknown or repeated name and the known ones.
std::vector<RenderLayer> parseRenderLayers(const std::string& list);

}  // namespace eclair
