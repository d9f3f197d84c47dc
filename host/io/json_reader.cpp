#include "io/json_reader.h"

#include <cmath>
#include <cstdint>

#include "io/text_file.h"
#include "scene/errors.h"

namespace eclair {
namespace {

std::string typeName(const nlohmann::json& v) { return v.type_name(); }

}  // namespace

std::optional<long long> integerWithin(const nlohmann::json& v, long long lo, long long hi) {
    if (v.is_number_unsigned()) {  // 0 to 2^64 - 1: compared unsigned, so 2^63 and above stay large
        const auto u = v.get<std::uint64_t>();
        if (hi < 0 || u > static_cast<std::uint64_t>(hi) || (lo > 0 && u < static_cast<std::uint64_t>(lo))) return std::nullopt;
        return static_cast<long long>(u);
    }
    if (!v.is_number_integer()) return std::nullopt;
    const auto i = v.get<std::int64_t>();
    if (i < lo || i > hi) return std::nullopt;
    return static_cast<long long>(i);
}

ObjectReader::ObjectReader(const nlohmann::json& value, std::string path, std::string file)
    : value_(value), path_(std::move(path)), file_(std::move(file)) {
    if (!value_.is_object()) {
        throw SceneError(file_ + ": " + (path_.empty() ? "top level" : path_) +
                         ": expected an object, got " + typeName(value_));
    }
}

std::string ObjectReader::keyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
}

void ObjectReader::fail(const std::string& key, const std::string& message) const {
    throw SceneError(file_ + ": " + keyPath(key) + ": " + message);
}

bool ObjectReader::has(const std::string& key) const { return value_.contains(key); }

const nlohmann::json& ObjectReader::child(const std::string& key) {
    if (!has(key)) fail(key, "missing required key");
    used_.insert(key);
    return value_.at(key);
}

double ObjectReader::requiredNumber(const std::string& key) {
    const nlohmann::json& v = child(key);
    if (!v.is_number()) fail(key, "expected a number, got " + typeName(v));
    double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, "must be finite (got " + formatNumber(d) + ")");
    return d;
}

double ObjectReader::number(const std::string& key, double fallback) {
    return has(key) ? requiredNumber(key) : fallback;
}

int ObjectReader::integer(const std::string& key, int fallback) {
    if (!has(key)) return fallback;
    const nlohmann::json& v = child(key);
    if (!v.is_number_integer()) fail(key, "expected an integer, got " + typeName(v));
    const std::optional<long long> i = integerWithin(v, -1'000'000'000LL, 1'000'000'000LL);
    if (!i) fail(key, "integer out of range (" + v.dump() + " is outside [-1000000000, 1000000000])");
    return static_cast<int>(*i);
}

bool ObjectReader::boolean(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const nlohmann::json& v = child(key);
    if (!v.is_boolean()) fail(key, "expected true or false, got " + typeName(v));
    return v.get<bool>();
}

std::string ObjectReader::requiredString(const std::string& key) {
    const nlohmann::json& v = child(key);
    if (!v.is_string()) fail(key, "expected a string, got " + typeName(v));
    return v.get<std::string>();
}

std::string ObjectReader::string(const std::string& key, const std::string& fallback) {
    return has(key) ? requiredString(key) : fallback;
}

glm::dvec3 ObjectReader::requiredVec3(const std::string& key) {
    const nlohmann::json& v = child(key);
    if (!v.is_array() || v.size() != 3) {
        fail(key, "expected an array of 3 numbers, got " +
                      (v.is_array() ? "an array of " + std::to_string(v.size()) : typeName(v)));
    }
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i) {
        const auto& e = v[static_cast<std::size_t>(i)];
        if (!e.is_number()) {
            fail(key, "element " + std::to_string(i) + ": expected a number, got " + typeName(e));
        }
        out[i] = e.get<double>();
        if (!std::isfinite(out[i])) fail(key, "element " + std::to_string(i) + " is not finite");
    }
    return out;
}

glm::dvec3 ObjectReader::vec3(const std::string& key, const glm::dvec3& fallback) {
    return has(key) ? requiredVec3(key) : fallback;
}

void ObjectReader::finish() const {
    for (const auto& item : value_.items()) {
        if (!used_.contains(item.key())) fail(item.key(), "unknown key");
    }
}

}  // namespace eclair
