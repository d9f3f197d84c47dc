// scene_validation.h — what every value of the scene model must satisfy before either backend
// sees it: finite numbers, ranges, unit normals, a camera with a view, resolved material indices,
// light sample counts, antialiasing settings, the image size. One set of rules: the readers check
// each item as they read it (so a message names the JSON key or the file's line), and
// sceneProblem checks the whole model after every load and every command-line override.
#pragma once

#include <string>

#include "scene/scene.h"

namespace eclair {

inline constexpr int kMaxRayDepth = 64;           // render.max_depth
inline constexpr int kMaxAreaLightSamples = 64;   // each of an area light's two sample counts

// One broken value: the key that holds it, in the scene format's words ("radius", "aa.max_spp",
// "materials.glass.kt"), and what is wrong with it ("must be > 0 (got -1)"). Empty: no problem.
struct SceneProblem {
    std::string key;
    std::string problem;
    explicit operator bool() const { return !problem.empty(); }
    std::string message() const { return key + ": " + problem; }
};

// The first problem of one item; keys are the item's own JSON keys.
SceneProblem cameraProblem(const Camera& camera);             // from, at, up, fov
SceneProblem imageSizeProblem(int width, int height);         // width, height
SceneProblem renderProblem(const RenderSettings& settings);   // max_depth, min_weight, ray_attenuation, aa.*
SceneProblem materialProblem(const Material& material);       // ka, kd, ks, n, diffuse, specular, kr, kt, ior
SceneProblem pointLightProblem(const PointLight& light);      // position, intensity, attenuation
SceneProblem areaLightProblem(const AreaLight& light);        // corner, edge_u, edge_v, samples, ...
SceneProblem sphereProblem(const Sphere& sphere);             // center, radius
SceneProblem triangleProblem(const Triangle& triangle);       // vertices, normals
SceneProblem coneProblem(const Cone& cone);                   // base, apex, base_radius, apex_radius
SceneProblem planeProblem(const Plane& plane);                // point, normal
// A colour or intensity: finite, each component >= 0 (key left empty).
SceneProblem colourProblem(const Vec3& colour);

// The first problem of the whole model, its key a path into the model: "image.width",
// "render.aa.spp", "materials.glass.kt" ("materials[3].kt" when unnamed), "spheres[2].radius",
// "triangles[7].material", "point_lights[0].intensity", "area_lights[1].samples".
SceneProblem sceneProblem(const Scene& scene);

// Throws SceneError "<where>: <key>: <problem>" when sceneProblem finds one.
void requireValidScene(const Scene& scene, const std::string& where);

}  // namespace eclair
