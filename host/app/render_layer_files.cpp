#include "app/render_layer_files.h"

#include "io/image_io.h"

namespace eclair {

std::string layerPath(const std::string& outputPath, RenderLayer layer) {
    return layerFilePath(outputPath, renderLayerName(layer));
}

std::vector<ImageLayer> imageLayersOf(const std::vector<LayerValues>& layers) {
    std::vector<ImageLayer> out;
    out.reserve(layers.size());
    for (const LayerValues& layer : layers) {
        out.push_back(ImageLayer{.name = renderLayerName(layer.layer),
                                 .channels = renderLayerChannels(layer.layer),
                                 .values = layer.values});
    }
    return out;
}

}  // namespace eclair
