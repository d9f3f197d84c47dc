#include <utility>

#include <nlohmann/json.hpp>

#include "app/ray_tree_text.h"

namespace eclair {
namespace {

using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x, v.y, v.z}); }

json lightJson(const LightTerm& light) {
    json occluders = json::array();
    for (const ShadowOccluder& o : light.occluders) {
        occluders.push_back({{"primitive", o.primitive}, {"index", o.index}, {"material", o.material},
                             {"crossings", o.crossings}});
    }
    return {{"type", light.area ? "area" : "point"}, {"index", light.index}, {"samples", light.samples},
            {"samples_in_front", light.samplesInFront}, {"samples_lit", light.samplesLit},
            {"n_dot_l", light.nDotL}, {"v_dot_r", light.vDotR}, {"attenuation", light.attenuation},
            {"transmittance", vec(light.transmittance)}, {"occluders", occluders},
            {light.fresnel ? "w_theta" : "ks", light.w}, {"diffuse", vec(light.diffuse)},
            {"specular", vec(light.specular)}};
}

// Each value's CPU, GPU and difference, keyed by its name.
json comparedValuesJson(const std::vector<ComparedValue>& compared) {
    json values = json::object();
    for (const ComparedValue& v : compared) {
        values[v.name] = {{"cpu", v.vector ? vec(v.cpu) : json(v.cpu.x)},
                          {"gpu", v.vector ? vec(v.gpu) : json(v.gpu.x)},
                          {"difference", v.difference}};
    }
    return values;
}

json nodeJson(const RayNode& node) {
    json j = {{"kind", rayNodeKindName(node.kind)}, {"depth", node.depth}, {"weight", node.weight},
              {"origin", vec(node.origin)}, {"direction", vec(node.direction)}};
    if (node.cut != RayCut::None) {
        j["cut"] = rayCutName(node.cut);
        return j;
    }
    j["hit"] = node.hit;
    j["intensity"] = vec(node.intensity);
    if (!node.hit) return j;
    j.update({{"primitive", node.primitive}, {"index", node.index}, {"material", node.material}});
    for (auto [key, value] : {std::pair{"distance", node.distance}, {"ray_attenuation", node.rayAttenuation},
                              {"kt", node.kt}, {"mirror_factor", node.mirrorFactor}, {"refract_factor", node.refractFactor}}) {
        j[key] = value;
    }
    for (auto [key, value] : {std::pair{"point", &node.point}, {"normal", &node.normal}, {"ambient", &node.ambient},
                              {"local", &node.local}, {"reflected", &node.reflected}, {"refracted", &node.refracted}}) {
        j[key] = vec(*value);
    }
    j["total_internal_reflection"] = node.totalInternalReflection;
    j["lights"] = json::array();
    for (const LightTerm& light : node.lights) j["lights"].push_back(lightJson(light));
    j["children"] = json::array();
    for (const RayNode& child : node.children) j["children"].push_back(nodeJson(child));
    return j;
}

}  // namespace

nlohmann::json rayTreeJson(const ExplainedSample& sample) {
    return {{"pixel", {sample.x, sample.y}},
            {"sample", sample.sample < 0 ? json(nullptr) : json(sample.sample)},
            {"film", {sample.filmX, sample.filmY}},
            {"intensity", vec(sample.root.intensity)},
            {"root", nodeJson(sample.root)}};
}

json rayTreeComparisonJson(const RayTreeComparison& comparison, const std::string& device) {
    json nodes = json::array();
    for (const ComparedNode& node : comparison.nodes) {
        json lights = json::array();
        for (const ComparedLight& light : node.lights) {
            lights.push_back({{"type", light.area ? "area" : "point"}, {"index", light.index},
                              {"values", comparedValuesJson(light.values)}});
        }
        nodes.push_back({{"path", node.path}, {"kind", rayNodeKindName(node.gpu->kind)}, {"depth", node.gpu->depth},
                         {"values", comparedValuesJson(node.values)}, {"lights", lights}});
    }
    return {{"device", device}, {"nodes", nodes}, {"mismatches", comparison.problems}};
}

}  // namespace eclair
