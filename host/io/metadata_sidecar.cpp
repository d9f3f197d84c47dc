#include "io/metadata_sidecar.h"

#include <nlohmann/json.hpp>

#include "io/image_io.h"
#include "io/text_file.h"
#include "scene/errors.h"

namespace eclair {

std::string metadataSidecarPath(const std::string& imagePath) { return imagePath + ".json"; }

std::string metadataJson(const ImageMetadata& metadata) {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (const auto& [key, value] : metadata.entries) object[key] = value;
    return object.dump(2) + "\n";
}

void writeMetadataSidecar(const std::string& imagePath, const ImageMetadata& metadata) {
    const std::string text = metadataJson(metadata);
    writeFileAtomically(metadataSidecarPath(imagePath), std::vector<std::uint8_t>(text.begin(), text.end()));
}

ImageMetadata readMetadataSidecar(const std::string& imagePath) {
    const std::string path = metadataSidecarPath(imagePath);
    return parseMetadataJson(readTextFile(path, "metadata file"), path);
}

ImageMetadata parseMetadataJson(const std::string& text, const std::string& path) {
    const nlohmann::json object = nlohmann::json::parse(text, nullptr, false);
    if (object.is_discarded() || !object.is_object()) throw SceneError(path + ": not a JSON object");
    ImageMetadata metadata;
    for (const auto& [key, value] : object.items()) {
        if (!value.is_string()) throw SceneError(path + ": " + key + ": expected a string (got " + value.type_name() + ")");
        metadata.set(key, value.get<std::string>());
    }
    return metadata;
}

}  // namespace eclair
