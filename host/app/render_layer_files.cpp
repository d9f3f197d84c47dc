#include "app/render_layer_files.h"

#include <filesystem>

#include "io/image_io.h"

namespace eclair {

std::string layerPath(const std::string& outputPath, RenderLayer layer) {
    std::filesystem::path p(outputPath);
    const std::string extension = p.extension().string();
    p.replace_extension();
    return p.string() + "." + renderLayerName(layer) + extension;
}

Image layerImage(const LayerValues& layer, int width, int height) {
    Image image(width, height);
    const std::size_t channels = std::size_t(renderLayerChannels(layer.layer));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        const float* v = &layer.values[i * channels];
        image.pixels[i] = channels == 1 ? glm::vec3(v[0]) : glm::vec3(v[0], v[1], v[2]);
    }
    return image;
}

std::vector<std::string> writeLayerFiles(const std::string& outputPath, const std::vector<LayerValues>& layers,
                                         int width, int height) {
    std::vector<std::string> written;
    for (const LayerValues& layer : layers) {
        written.push_back(layerPath(outputPath, layer.layer));
        writeImage(written.back(), layerImage(layer, width, height));
    }
    return written;
}

}  // namespace eclair
