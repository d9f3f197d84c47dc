// render_layer_files.h — `render --aov`: each extra layer written beside the beauty image as
// OUT.<layer>.<ext> (.png or .pfm, the output's format), a one-channel layer as grey.
#pragma once

#include <string>
#include <vector>

#include "scene/image.h"
#include "scene/render_layers.h"

namespace eclair {

// "out/a.png" and depth -> "out/a.depth.png".
std::string layerPath(const std::string& outputPath, RenderLayer layer);

// The layer as an image of the given size (one channel repeated in R, G and B).
Image layerImage(const LayerValues& layer, int width, int height);

// Writes every layer atomically next to outputPath; returns the paths written.
std::vector<std::string> writeLayerFiles(const std::string& outputPath, const std::vector<LayerValues>& layers,
                                         int width, int height);

}  // namespace eclair
