#include "io/metadata_sidecar.h"

#include <nlohmann/json.hpp>

#include "io/image_io.h"
#include "io/text_file.h"
#include "scene/errors.h"

namespace eclair {

std::string metadataSidecarPath(const std::string& imagePath) { return imagePath + ".json"; }

void writeMetadataSidecar(const std::string& imagePath, const ImageMetadata& metadata) {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (const auto& [key, value] : metadata.entries) object[key] = value;
    const std::string text = object.dump(2) + "\n";
    writeFileAtomically(metadataSidecarPath(imagePath), std::vector<std::uint8_t>(text.begin(), text.end()));
}

ImageMetadata readMetadataSidecar(const std::string& imagePath) {
    const std::string path = metadataSidecarPath(imagePath);
    const std::string text = readTextFile(path, "metadata file");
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
