// render_layer_files.h — `render --aov`: the renderers' layers (scene/render_layers.h) as the
// named layers an output file carries (scene/image_file.h): EXR layers, or OUT.<layer>.<ext>
// beside a PNG, HDR or PFM image (io/image_io.h, layerFilePath).
#pragma once

#include <string>
#include <vector>

#include "scene/image_file.h"
#include "scene/render_layers.h"

namespace eclair {

// "out/a.png" and depth -> "out/a.depth.png": where a format without layers puts the layer.
std::string layerPath(const std::string& outputPath, RenderLayer layer);

// Each layer under its --aov name, with its channel count and values unchanged.
std::vector<ImageLayer> imageLayersOf(const std::vector<LayerValues>& layers);

}  // namespace eclair
