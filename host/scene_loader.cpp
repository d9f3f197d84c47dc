#include "scene_loader.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>

#include "errors.h"
#include "json_reader.h"

namespace eclair {
namespace {

using nlohmann::json;

constexpr int kMaxImageSide = 16384;
constexpr int kMaxDepthLimit = 64;
constexpr int kMaxAreaSamples = 64;

// Line and column of a byte offset, for messages about malformed JSON.
std::string lineColumn(std::string_view text, std::size_t offset) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

std::string indexPath(const std::string& array, std::size_t i) {
    return array + "[" + std::to_string(i) + "]";
}

void readCamera(ObjectReader r, Camera& camera) {
    camera.from = r.vec3("from", camera.from);
    camera.at = r.vec3("at", camera.at);
    camera.up = r.vec3("up", camera.up);
    camera.fov = r.number("fov", camera.fov);
    if (!(camera.fov > 0.0 && camera.fov < 180.0)) {
        r.fail("fov", "vertical field of view must be in (0, 180) degrees");
    }
    glm::dvec3 view = camera.at - camera.from;
    if (glm::length(view) == 0.0) r.fail("at", "must differ from camera.from");
    double upLength = glm::length(camera.up);
    if (upLength == 0.0) r.fail("up", "must not be the zero vector");
    if (glm::length(glm::cross(view / glm::length(view), camera.up / upLength)) < 1e-9) {
        r.fail("up", "must not be parallel to the viewing direction");
    }
    r.finish();
}

void readImage(ObjectReader r, Scene& scene) {
    scene.width = r.integer("width", scene.width);
    scene.height = r.integer("height", scene.height);
    if (scene.width < 1 || scene.width > kMaxImageSide) {
        r.fail("width", "must be in [1, " + std::to_string(kMaxImageSide) + "]");
    }
    if (scene.height < 1 || scene.height > kMaxImageSide) {
        r.fail("height", "must be in [1, " + std::to_string(kMaxImageSide) + "]");
    }
    r.finish();
}

void readRender(ObjectReader r, RenderSettings& s) {
    s.maxDepth = r.integer("max_depth", s.maxDepth);
    if (s.maxDepth < 0 || s.maxDepth > kMaxDepthLimit) {
        r.fail("max_depth", "must be in [0, " + std::to_string(kMaxDepthLimit) + "]");
    }
    s.minWeight = requireInRange(r, "min_weight", r.number("min_weight", s.minWeight), 0.0, 1.0);
    s.rayAttenuation =
        requireAttenuation(r, "ray_attenuation", r.vec3("ray_attenuation", s.rayAttenuation));
    s.shadows = r.boolean("shadows", s.shadows);
    r.finish();
}

Material readMaterial(ObjectReader r, const std::string& name) {
    Material m;
    m.name = name;
    m.ka = requireNonNegative(r, "ka", r.number("ka", m.ka));
    m.kd = requireNonNegative(r, "kd", r.number("kd", m.kd));
    m.ks = requireNonNegative(r, "ks", r.number("ks", m.ks));
    m.shininess = requireNonNegative(r, "n", r.number("n", m.shininess));
    m.diffuse = requireNonNegative(r, "diffuse", r.vec3("diffuse", m.diffuse));
    m.specular = requireNonNegative(r, "specular", r.vec3("specular", m.specular));
    m.kr = requireInRange(r, "kr", r.number("kr", m.kr), 0.0, 1.0);
    m.kt = requireInRange(r, "kt", r.number("kt", m.kt), 0.0, 1.0);
    m.ior = requirePositive(r, "ior", r.number("ior", m.ior));
    m.fresnel = r.boolean("fresnel", m.fresnel);
    r.finish();
    return m;
}

void readLight(ObjectReader r, Scene& scene) {
    std::string type = r.requiredString("type");
    if (type == "point") {
        PointLight light;
        light.position = r.requiredVec3("position");
        light.intensity = requireNonNegative(r, "intensity", r.vec3("intensity", light.intensity));
        light.attenuation =
            requireAttenuation(r, "attenuation", r.vec3("attenuation", light.attenuation));
        scene.pointLights.push_back(light);
    } else if (type == "area") {
        AreaLight light;
        light.corner = r.requiredVec3("corner");
        light.edgeU = r.requiredVec3("edge_u");
        light.edgeV = r.requiredVec3("edge_v");
        if (glm::length(light.edgeU) == 0.0) r.fail("edge_u", "must not be the zero vector");
        if (glm::length(light.edgeV) == 0.0) r.fail("edge_v", "must not be the zero vector");
        if (glm::length(glm::cross(glm::normalize(light.edgeU), glm::normalize(light.edgeV))) <
            1e-9) {
            r.fail("edge_v", "must not be parallel to edge_u");
        }
        if (r.has("samples")) {
            const json& s = r.child("samples");
            if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() ||
                !s[1].is_number_integer()) {
                r.fail("samples", "expected an array of 2 integers");
            }
            light.samplesU = s[0].get<int>();
            light.samplesV = s[1].get<int>();
            if (light.samplesU < 1 || light.samplesU > kMaxAreaSamples || light.samplesV < 1 ||
                light.samplesV > kMaxAreaSamples) {
                r.fail("samples", "each count must be in [1, " + std::to_string(kMaxAreaSamples) +
                                      "]");
            }
        }
        light.intensity = requireNonNegative(r, "intensity", r.vec3("intensity", light.intensity));
        light.attenuation =
            requireAttenuation(r, "attenuation", r.vec3("attenuation", light.attenuation));
        scene.areaLights.push_back(light);
    } else {
        r.fail("type", "unknown light type \"" + type + "\" (expected \"point\" or \"area\")");
    }
    r.finish();
}

std::uint32_t materialIndex(ObjectReader& r, const std::map<std::string, std::uint32_t>& names) {
    std::string name = r.requiredString("material");
    auto it = names.find(name);
    if (it == names.end()) {
        std::string known;
        for (const auto& [n, i] : names) known += (known.empty() ? "" : ", ") + n;
        r.fail("material", "unknown material \"" + name + "\" (defined: " +
                               (known.empty() ? "none" : known) + ")");
    }
    return it->second;
}

void readObject(ObjectReader r, Scene& scene, const std::map<std::string, std::uint32_t>& names) {
    std::string type = r.requiredString("type");
    if (type == "sphere") {
        Sphere s;
        s.center = r.requiredVec3("center");
        s.radius = requirePositive(r, "radius", r.requiredNumber("radius"));
        s.material = materialIndex(r, names);
        scene.spheres.push_back(s);
    } else if (type == "plane") {
        Plane p;
        p.point = r.requiredVec3("point");
        glm::dvec3 normal = r.requiredVec3("normal");
        if (glm::length(normal) == 0.0) r.fail("normal", "must not be the zero vector");
        p.normal = glm::normalize(normal);
        p.material = materialIndex(r, names);
        scene.planes.push_back(p);
    } else {
        r.fail("type", "unknown object type \"" + type + "\" (expected \"sphere\" or \"plane\")");
    }
    r.finish();
}

const json& requireArray(ObjectReader& r, const std::string& key) {
    const json& v = r.child(key);
    if (!v.is_array()) r.fail(key, std::string("expected an array, got ") + v.type_name());
    return v;
}

}  // namespace

Scene parseSceneJson(std::string_view text, const std::string& sourceName) {
    json document;
    try {
        document = json::parse(text.begin(), text.end(), nullptr, true, /*ignore_comments=*/true);
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        if (auto colon = what.find("syntax error"); colon != std::string::npos) {
            what = what.substr(colon);
        }
        throw SceneError(sourceName + ":" + lineColumn(text, e.byte == 0 ? 0 : e.byte - 1) +
                         ": malformed JSON: " + what);
    } catch (const json::exception& e) {
        // e.g. out_of_range 406 for a number like 1e999 that overflows a double
        std::string what = e.what();
        if (auto bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
        throw SceneError(sourceName + ": malformed JSON: " + what);
    }

    Scene scene;
    scene.sourcePath = sourceName;
    ObjectReader top(document, "", sourceName);
    top.string("description", "");
    if (top.has("camera")) readCamera(ObjectReader(top.child("camera"), "camera", sourceName), scene.camera);
    if (top.has("image")) readImage(ObjectReader(top.child("image"), "image", sourceName), scene);
    scene.background = requireNonNegative(top, "background", top.vec3("background", scene.background));
    scene.ambient = requireNonNegative(top, "ambient", top.vec3("ambient", scene.ambient));
    if (top.has("render")) readRender(ObjectReader(top.child("render"), "render", sourceName), scene.render);

    std::map<std::string, std::uint32_t> names;
    if (top.has("materials")) {
        ObjectReader materials(top.child("materials"), "materials", sourceName);
        for (const auto& item : top.child("materials").items()) {
            names[item.key()] = static_cast<std::uint32_t>(scene.materials.size());
            scene.materials.push_back(readMaterial(
                ObjectReader(materials.child(item.key()), "materials." + item.key(), sourceName),
                item.key()));
        }
    }
    if (top.has("lights")) {
        const json& lights = requireArray(top, "lights");
        for (std::size_t i = 0; i < lights.size(); ++i) {
            readLight(ObjectReader(lights[i], indexPath("lights", i), sourceName), scene);
        }
    }
    if (top.has("objects")) {
        const json& objects = requireArray(top, "objects");
        for (std::size_t i = 0; i < objects.size(); ++i) {
            readObject(ObjectReader(objects[i], indexPath("objects", i), sourceName), scene, names);
        }
    }
    top.finish();
    return scene;
}

Scene loadScene(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw SceneError(path + ": cannot open scene file: " + std::strerror(errno));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw SceneError(path + ": read error: " + std::strerror(errno));
    return parseSceneJson(text.str(), path);
}

}  // namespace eclair
