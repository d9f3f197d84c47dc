// json_reader.h — typed, path-aware access to a JSON object, so every scene error names its key.
// Value ranges are the scene model's rules (scene/scene_validation.h), failed here by key.
//
//   ObjectReader camera(json["camera"], "camera", file);
//   scene.camera.fov = camera.number("fov", 40.0);   // "file: camera.fov: expected a number"
//   camera.finish();                                 // "file: camera.foo: unknown key"
#pragma once

#include <optional>
#include <set>
#include <string>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace eclair {

// The value of `v` when it is a JSON integer in [lo, hi]; nullopt for any other value, including
// integers beyond 64 bits' range (never wrapped into it).
std::optional<long long> integerWithin(const nlohmann::json& v, long long lo, long long hi);

class ObjectReader {
public:
    ObjectReader(const nlohmann::json& value, std::string path, std::string file);

    bool has(const std::string& key) const;
    const nlohmann::json& child(const std::string& key);  // marks the key as used

    double number(const std::string& key, double fallback);
    double requiredNumber(const std::string& key);
    int integer(const std::string& key, int fallback);
    bool boolean(const std::string& key, bool fallback);
    std::string string(const std::string& key, const std::string& fallback);
    std::string requiredString(const std::string& key);
    glm::dvec3 vec3(const std::string& key, const glm::dvec3& fallback);
    glm::dvec3 requiredVec3(const std::string& key);

    // Throws for the first key that no accessor read.
    void finish() const;

    // "file: path.key: message" as a SceneError.
    [[noreturn]] void fail(const std::string& key, const std::string& message) const;
    std::string keyPath(const std::string& key) const;
    const std::string& file() const { return file_; }

private:
    const nlohmann::json& value_;
    std::string path_;
    std::string file_;
    std::set<std::string> used_;
};

}  // namespace eclair
