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
    j["primitive"] = node.primitive;
    j["index"] = node.index;
    j["material"] = node.material;
    j["distance"] = node.distance;
    j["ray_attenuation"] = node.rayAttenuation;
    j["point"] = vec(node.point);
    j["normal"] = vec(node.normal);
    j["ambient"] = vec(node.ambient);
    j["lights"] = json::array();
    for (const LightTerm& light : node.lights) j["lights"].push_back(lightJson(light));
    j["local"] = vec(node.local);
    j["kt"] = node.kt;
    j["mirror_factor"] = node.mirrorFactor;
    j["refract_factor"] = node.refractFactor;
    j["total_internal_reflection"] = node.totalInternalReflection;
    j["reflected"] = vec(node.reflected);
    j["refracted"] = vec(node.refracted);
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

}  // namespace eclair
