// scene_fuzz.cpp — libFuzzer target for scene validation and the BVH build: the input bytes
// choose a structurally valid JSON scene (every object type, lights, materials, a placed mesh
// with a transform) whose numbers range over all finite doubles and their edge cases, which
// byte-level mutation of JSON text rarely reaches. The loader validates it; an accepted scene
// goes through the oracle of fuzz_oracle.h (BVH invariants, a finite 4 x 4 CPU render).
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <fuzzer/FuzzedDataProvider.h>
#include <nlohmann/json.hpp>

#include "fuzz_oracle.h"
#include "io/scene_loader.h"

namespace {

using nlohmann::json;

// A number: mostly ordinary scene values, sometimes an edge case or any finite double.
double number(FuzzedDataProvider& in) {
    static constexpr double kEdges[] = {0.0, -0.0, 1.0, -1.0, 0.5, 1e-300, -1e-300, 4.9e-324, 1e-12, 1e12,
                                        1e19, -1e19, 1e154, 1e300, -1e300, DBL_MAX, -DBL_MAX, 180.0, 1e-9};
    switch (in.ConsumeIntegralInRange(0, 7)) {
    case 0: return in.PickValueInArray(kEdges);
    case 1: return in.ConsumeFloatingPoint<double>();
    default: return in.ConsumeFloatingPointInRange(-20.0, 20.0);
    }
}

// Values the loader requires to be >= 0 or in [0, 1]: mostly valid, so that scenes get past
// validation to the BVH and the render, sometimes anything.
double nonNegative(FuzzedDataProvider& in) { return in.ConsumeIntegralInRange(0, 7) == 0 ? number(in) : std::abs(number(in)); }
double fraction(FuzzedDataProvider& in) { return in.ConsumeIntegralInRange(0, 7) == 0 ? number(in) : in.ConsumeProbability<double>(); }

json vec3(FuzzedDataProvider& in) { return json::array({number(in), number(in), number(in)}); }
json colour(FuzzedDataProvider& in) { return json::array({nonNegative(in), nonNegative(in), nonNegative(in)}); }

json material(FuzzedDataProvider& in) {
    json m = json::object();
    for (const char* key : {"ka", "kd", "ks", "n", "ior"}) {
        if (in.ConsumeBool()) m[key] = nonNegative(in);
    }
    for (const char* key : {"kr", "kt"}) {
        if (in.ConsumeBool()) m[key] = fraction(in);
    }
    for (const char* key : {"diffuse", "specular"}) {
        if (in.ConsumeBool()) m[key] = colour(in);
    }
    if (in.ConsumeBool()) m["fresnel"] = in.ConsumeBool();
    return m;
}

json light(FuzzedDataProvider& in) {
    json l = json::object();
    if (in.ConsumeBool()) {
        l["type"] = "point";
        l["position"] = vec3(in);
    } else {
        l["type"] = "area";
        l["corner"] = vec3(in);
        l["edge_u"] = vec3(in);
        l["edge_v"] = vec3(in);
        l["samples"] = json::array({in.ConsumeIntegralInRange(0, 5), in.ConsumeIntegralInRange(0, 5)});
    }
    if (in.ConsumeBool()) l["intensity"] = colour(in);
    if (in.ConsumeBool()) l["attenuation"] = colour(in);
    return l;
}

json object(FuzzedDataProvider& in, int materials) {
    json o = json::object();
    const std::string name = "m" + std::to_string(in.ConsumeIntegralInRange(0, materials - 1));
    switch (in.ConsumeIntegralInRange(0, 6)) {
    case 0: o = {{"type", "sphere"}, {"center", vec3(in)}, {"radius", nonNegative(in)}}; break;
    case 1: o = {{"type", "plane"}, {"point", vec3(in)}, {"normal", vec3(in)}}; break;
    case 2:
        o = {{"type", "triangle"}, {"vertices", json::array({vec3(in), vec3(in), vec3(in)})}};
        if (in.ConsumeBool()) o["normals"] = json::array({vec3(in), vec3(in), vec3(in)});
        break;
    case 3:
        o = {{"type", "cone"}, {"base", vec3(in)}, {"apex", vec3(in)}, {"base_radius", nonNegative(in)},
             {"apex_radius", nonNegative(in)}};
        break;
    case 4: o = {{"type", "cylinder"}, {"base", vec3(in)}, {"apex", vec3(in)}, {"radius", nonNegative(in)}}; break;
    default: {
        o = {{"type", in.ConsumeBool() ? "mesh" : "include"},
             {"file", in.ConsumeIntegralInRange(0, 15) != 0 ? "meshes/l_prism.obj" : "meshes/icosphere.obj"}};
        json t = json::object();
        if (in.ConsumeBool()) t["scale"] = in.ConsumeBool() ? json(number(in)) : vec3(in);
        if (in.ConsumeBool()) t["rotate"] = {{"axis", vec3(in)}, {"degrees", number(in)}};
        if (in.ConsumeBool()) t["translate"] = vec3(in);
        o["transform"] = t;
        if (in.ConsumeBool()) return o;  // the mesh's own materials
        break;
    }
    }
    o["material"] = name;
    return o;
}

// Enough objects for every kind to meet every other in one BVH; more only slow each execution
// (the icosphere's 320 triangles, read and built again each time: one mesh in 16; the L prism
// has n-gons and a material library, smooth normals come with triangles too), not reach new code.
constexpr std::size_t kMaxObjects = 16;

json scene(FuzzedDataProvider& in) {
    // Each camera key a quarter of the time: a random camera is mostly an invalid one.
    json s = json::object();
    json camera = json::object();
    for (const char* key : {"from", "at", "up"}) {
        if (in.ConsumeIntegralInRange(0, 3) == 0) camera[key] = vec3(in);
    }
    if (in.ConsumeIntegralInRange(0, 3) == 0) camera["fov"] = in.ConsumeBool() ? number(in) : in.ConsumeFloatingPointInRange(0.0, 180.0);
    s["camera"] = camera;
    if (in.ConsumeBool()) s["background"] = colour(in);
    if (in.ConsumeBool()) s["ambient"] = colour(in);
    json render = json::object();
    if (in.ConsumeBool()) render["max_depth"] = in.ConsumeIntegralInRange(0, 3);
    if (in.ConsumeBool()) render["min_weight"] = fraction(in);
    if (in.ConsumeBool()) render["ray_attenuation"] = colour(in);
    if (in.ConsumeBool()) render["shadows"] = in.ConsumeBool();
    s["render"] = render;
    const int materials = in.ConsumeIntegralInRange(1, 3);
    for (int m = 0; m < materials; ++m) s["materials"]["m" + std::to_string(m)] = material(in);
    s["lights"] = json::array();
    for (int n = in.ConsumeIntegralInRange(0, 3); n > 0; --n) s["lights"].push_back(light(in));
    s["objects"] = json::array();
    while (in.remaining_bytes() > 0 && s["objects"].size() < kMaxObjects) s["objects"].push_back(object(in, materials));
    return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string source = std::string(eclair::fuzz::scenesFolder()) + "/fuzz-scene.json";
    FuzzedDataProvider input(data, size);
    const std::string text = scene(input).dump();
    static const bool verbose = std::getenv("ECLAIR_FUZZ_VERBOSE") != nullptr;
    if (verbose) std::fprintf(stderr, "fuzz scene: %s\n", text.c_str());
    return eclair::fuzz::runTarget(data, size, [&](std::string_view) { return eclair::parseSceneJson(text, source); });
}
