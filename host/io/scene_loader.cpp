#include "io/scene_loader.h"

#include <cctype>
#include <filesystem>
#include <map>
#include <memory>

#include <glm/geometric.hpp>

#include "io/json_reader.h"
#include "io/nff_reader.h"
#include "io/obj_reader.h"
#include "io/text_file.h"
#include "scene/antialiasing.h"
#include "scene/errors.h"
#include "scene/scene_merge.h"
#include "scene/scene_validation.h"

namespace eclair {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Where a scene is being loaded from: the folder relative paths start in, the chain of files
// being included (to refuse cycles), and how many files and bytes the whole load has read so far.
struct LoadContext {
    fs::path directory;
    std::vector<std::string> chain;  // canonical paths, outermost first
    std::shared_ptr<std::size_t> filesRead = std::make_shared<std::size_t>(0);
    std::shared_ptr<ReadBudget> bytesRead = std::make_shared<ReadBudget>();
};

// Counts one more file (scene, include or mesh) read by this load; refuses the one past the limit.
void countFile(const LoadContext& context, const std::string& path) {
    if (++*context.filesRead > kMaxSceneFiles) {
        throw SceneError(path + ": the scene reads more than " + std::to_string(kMaxSceneFiles) +
                         " files (every include and mesh counts each time it is read)");
    }
}

Scene loadSceneFile(const std::string& path, LoadContext context);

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

// Fails at the key of `problem` (scene/scene_validation.h's rules for the item `r` holds).
void failOn(const ObjectReader& r, const SceneProblem& problem) {
    if (problem) r.fail(problem.key, problem.problem);
}

void readCamera(ObjectReader r, Camera& camera) {
    camera.from = r.vec3("from", camera.from);
    camera.at = r.vec3("at", camera.at);
    camera.up = r.vec3("up", camera.up);
    camera.fov = r.number("fov", camera.fov);
    failOn(r, cameraProblem(camera));
    r.finish();
}

void readImage(ObjectReader r, Scene& scene) {
    scene.width = r.integer("width", scene.width);
    scene.height = r.integer("height", scene.height);
    failOn(r, imageSizeProblem(scene.width, scene.height));
    if (r.has("transfer")) {
        const std::string name = r.string("transfer", transferName(scene.transfer));
        if (auto t = transferNamed(name)) {
            scene.transfer = *t;
        } else {
            r.fail("transfer", "unknown transfer \"" + name + "\" (expected srgb or linear)");
        }
    }
    r.finish();
}

void readRender(ObjectReader r, RenderSettings& s) {
    s.maxDepth = r.integer("max_depth", s.maxDepth);
    s.minWeight = r.number("min_weight", s.minWeight);
    s.rayAttenuation = r.vec3("ray_attenuation", s.rayAttenuation);
    s.shadows = r.boolean("shadows", s.shadows);
    if (r.has("aa")) {
        ObjectReader aa(r.child("aa"), r.keyPath("aa"), r.file());
        const std::string mode = aa.string("mode", aaModeName(s.aa.mode));
        if (auto m = aaModeNamed(mode)) {
            s.aa.mode = *m;
        } else {
            aa.fail("mode", "unknown mode \"" + mode + "\" (expected none, uniform or adaptive)");
        }
        s.aa.spp = aa.integer("spp", s.aa.spp);
        s.aa.baseSpp = aa.integer("base_spp", s.aa.baseSpp);
        s.aa.maxSpp = aa.integer("max_spp", s.aa.maxSpp);
        s.aa.threshold = aa.number("threshold", s.aa.threshold);
        s.aa.sweepUps = aa.integer("sweep_ups", s.aa.sweepUps);
        const int seed = aa.integer("seed", 0);
        if (seed < 0) aa.fail("seed", "must not be negative");
        s.aa.seed = static_cast<std::uint32_t>(seed);
        aa.finish();
    }
    failOn(r, renderProblem(s));
    r.finish();
}

Material readMaterial(ObjectReader r, const std::string& name) {
    Material m;
    m.name = name;
    m.ka = r.number("ka", m.ka);
    m.kd = r.number("kd", m.kd);
    m.ks = r.number("ks", m.ks);
    m.shininess = r.number("n", m.shininess);
    m.diffuse = r.vec3("diffuse", m.diffuse);
    m.specular = r.vec3("specular", m.specular);
    m.kr = r.number("kr", m.kr);
    m.kt = r.number("kt", m.kt);
    m.ior = r.number("ior", m.ior);
    m.fresnel = r.boolean("fresnel", m.fresnel);
    failOn(r, materialProblem(m));
    r.finish();
    return m;
}

void readLight(ObjectReader r, Scene& scene) {
    std::string type = r.requiredString("type");
    if (type == "point") {
        PointLight light;
        light.position = r.requiredVec3("position");
        light.intensity = r.vec3("intensity", light.intensity);
        light.attenuation = r.vec3("attenuation", light.attenuation);
        failOn(r, pointLightProblem(light));
        scene.pointLights.push_back(light);
    } else if (type == "area") {
        AreaLight light;
        light.corner = r.requiredVec3("corner");
        light.edgeU = r.requiredVec3("edge_u");
        light.edgeV = r.requiredVec3("edge_v");
        if (r.has("samples")) {
            // Exact integers in range: a count read through a narrower type would wrap
            // (2^32 + 1 read as 1).
            const json& s = r.child("samples");
            if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() || !s[1].is_number_integer()) {
                r.fail("samples", "expected an array of 2 integers");
            }
            const std::optional<long long> u = integerWithin(s[0], 1, kMaxAreaLightSamples);
            const std::optional<long long> v = integerWithin(s[1], 1, kMaxAreaLightSamples);
            if (!u || !v) {
                r.fail("samples", "each count must be in [1, " + std::to_string(kMaxAreaLightSamples) + "] (got " + s[0].dump() +
                                      " x " + s[1].dump() + ")");
            }
            light.samplesU = static_cast<int>(*u);
            light.samplesV = static_cast<int>(*v);
        }
        light.intensity = r.vec3("intensity", light.intensity);
        light.attenuation = r.vec3("attenuation", light.attenuation);
        failOn(r, areaLightProblem(light));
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

// An array of three points as an object {"0": p0, "1": p1, "2": p2}, so that errors name
// "key.1" through an ObjectReader.
json numberedPoints(ObjectReader& r, const std::string& key) {
    const json& points = r.child(key);
    if (!points.is_array() || points.size() != 3) r.fail(key, "expected an array of 3 points");
    json numbered = json::object();
    for (std::size_t k = 0; k < 3; ++k) numbered[std::to_string(k)] = points[k];
    return numbered;
}

// A direction the model holds normalised: refused when zero, which has no direction.
Vec3 requiredUnitVector(ObjectReader& r, const std::string& key) {
    Vec3 v = r.requiredVec3(key);
    if (glm::length(v) == 0.0) r.fail(key, "must not be the zero vector");
    return glm::normalize(v);
}

// {"scale": s or [sx, sy, sz], "rotate": {"axis": [x, y, z], "degrees": a}, "translate": [..]}:
// scale first, then rotate, then translate.
Transform readTransform(ObjectReader r) {
    Vec3 scale(1.0);
    if (r.has("scale")) {
        const json& v = r.child("scale");
        if (v.is_number()) {
            scale = Vec3(v.get<double>());
        } else {
            scale = r.vec3("scale", scale);
        }
        if (scale.x == 0.0 || scale.y == 0.0 || scale.z == 0.0) r.fail("scale", "must not be zero");
    }
    Vec3 axis(0.0, 1.0, 0.0);
    double degrees = 0.0;
    if (r.has("rotate")) {
        ObjectReader rotate(r.child("rotate"), r.keyPath("rotate"), r.file());
        axis = rotate.requiredVec3("axis");
        degrees = rotate.requiredNumber("degrees");
        if (glm::length(axis) == 0.0) rotate.fail("axis", "must not be the zero vector");
        rotate.finish();
    }
    Vec3 translate = r.vec3("translate", Vec3(0.0));
    r.finish();
    return Transform::placement(scale, axis, degrees, translate);
}

void readObject(ObjectReader r, Scene& scene, const std::map<std::string, std::uint32_t>& names,
                const LoadContext& context) {
    std::string type = r.requiredString("type");
    if (type == "sphere") {
        Sphere s;
        s.center = r.requiredVec3("center");
        s.radius = r.requiredNumber("radius");
        failOn(r, sphereProblem(s));
        s.material = materialIndex(r, names);
        scene.spheres.push_back(s);
    } else if (type == "plane") {
        Plane p;
        p.point = r.requiredVec3("point");
        p.normal = requiredUnitVector(r, "normal");
        failOn(r, planeProblem(p));
        p.material = materialIndex(r, names);
        scene.planes.push_back(p);
    } else if (type == "triangle") {
        Triangle t;
        const json vertices = numberedPoints(r, "vertices");
        ObjectReader v(vertices, r.keyPath("vertices"), r.file());
        for (std::size_t k = 0; k < 3; ++k) t.vertex[k] = v.requiredVec3(std::to_string(k));
        if (r.has("normals")) {
            const json normals = numberedPoints(r, "normals");
            ObjectReader n(normals, r.keyPath("normals"), r.file());
            for (std::size_t k = 0; k < 3; ++k) t.normal[k] = requiredUnitVector(n, std::to_string(k));
            t.smooth = true;
        }
        failOn(r, triangleProblem(t));
        t.material = materialIndex(r, names);
        scene.triangles.push_back(t);
    } else if (type == "cone" || type == "cylinder") {
        Cone c;
        c.base = r.requiredVec3("base");
        c.apex = r.requiredVec3("apex");
        if (type == "cylinder") {
            c.baseRadius = c.apexRadius = r.requiredNumber("radius");
        } else {
            c.baseRadius = r.requiredNumber("base_radius");
            c.apexRadius = r.requiredNumber("apex_radius");
        }
        if (SceneProblem p = coneProblem(c); p && type == "cylinder" && p.key.ends_with("_radius")) {
            r.fail("radius", "must be > 0 (got " + formatNumber(c.baseRadius) + ")");  // a cylinder's one radius
        } else {
            failOn(r, p);
        }
        c.material = materialIndex(r, names);
        scene.cones.push_back(c);
    } else if (type == "mesh" || type == "include") {
        const std::string file = r.requiredString("file");
        const fs::path path = context.directory / file;
        MergeOptions options;
        if (r.has("transform")) options.transform = readTransform(ObjectReader(r.child("transform"), r.keyPath("transform"), r.file()));
        if (r.has("material")) options.material = materialIndex(r, names);
        Scene part;
        try {
            if (type == "mesh") {
                std::string ext = path.extension().string();
                if (ext != ".obj" && ext != ".OBJ") r.fail("file", "a mesh must be an .obj file (use \"include\" for scenes)");
                countFile(context, path.string());
                part = readObj(path.string(), *context.bytesRead);
            } else {
                options.lights = r.boolean("lights", true);
                part = loadSceneFile(path.string(), context);
            }
        } catch (const SceneError& e) {
            throw SceneError(r.file() + ": " + r.keyPath("file") + ": in \"" + file + "\": " + e.what());
        }
        mergeScene(scene, part, options, r.file() + ": " + r.keyPath("file"));
        scene.notes.insert(scene.notes.end(), part.notes.begin(), part.notes.end());
    } else {
        r.fail("type", "unknown object type \"" + type +
                           "\" (expected sphere, plane, triangle, cone, cylinder, mesh or include)");
    }
    r.finish();
}

const json& requireArray(ObjectReader& r, const std::string& key) {
    const json& v = r.child(key);
    if (!v.is_array()) r.fail(key, std::string("expected an array, got ") + v.type_name());
    return v;
}

Scene parseJson(std::string_view text, const std::string& sourceName, const LoadContext& context) {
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
    scene.background = top.vec3("background", scene.background);
    if (SceneProblem p = colourProblem(scene.background)) top.fail("background", p.problem);
    scene.ambient = top.vec3("ambient", scene.ambient);
    if (SceneProblem p = colourProblem(scene.ambient)) top.fail("ambient", p.problem);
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
            readObject(ObjectReader(objects[i], indexPath("objects", i), sourceName), scene, names, context);
        }
    }
    top.finish();
    return scene;
}

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

Scene loadSceneFile(const std::string& path, LoadContext context) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(path, ec);
    std::string key = ec ? path : canonical.string();
    for (const std::string& outer : context.chain) {
        if (outer == key) throw SceneError(path + ": includes itself (an include cycle)");
    }
    if (int(context.chain.size()) >= kMaxIncludeDepth) {
        throw SceneError(path + ": includes nested deeper than " + std::to_string(kMaxIncludeDepth));
    }
    countFile(context, path);
    context.chain.push_back(key);
    context.directory = fs::path(path).parent_path();

    const std::string ext = lowerExtension(path);
    if (ext == ".obj") {
        Scene scene = readObj(path, *context.bytesRead);
        frameMeshScene(scene);
        return scene;
    }
    const std::string text = readTextFile(path, "scene file", context.bytesRead.get());
    if (ext == ".nff") return parseNff(text, path);
    if (ext == ".json") return parseJson(text, path, context);
    throw SceneError(path + ": unknown scene format \"" + ext + "\" (expected .json, .nff or .obj)");
}

}  // namespace

Scene parseSceneJson(std::string_view text, const std::string& sourceName) {
    LoadContext context;
    context.directory = fs::path(sourceName).parent_path();
    Scene scene = parseJson(text, sourceName, context);
    requireValidScene(scene, sourceName);
    return scene;
}

Scene loadScene(const std::string& path, std::uint64_t maxBytes) {
    LoadContext context;
    context.bytesRead->limit = maxBytes;
    Scene scene = loadSceneFile(path, context);
    requireValidScene(scene, path);
    return scene;
}

}  // namespace eclair
