// scene_validation.h — what every value of the scene model must satisfy before either backend
// sees it: finite numbers, ranges, unit normals, a camera with a view, resolved material indices,
// light sample counts, antialiasing settings, the image size. One set of rules: the readers check
// each item as they read it (so a message names the JSON key or the file's line), and
// sceneProblem checks the whole model after every load and every command-line override.
#pragma once

#include <cstddef>
#include <string>

#include "scene/scene.h"

namespace eclair {

inline constexpr int kMaxRayDepth = 64;           // render.max_depth
inline constexpr int kMaxAreaLightSamples = 64;   // each of an area light's two sample counts

// Numeric ranges (docs/scene-format.md, "Limits"). Under them every product the illumination
// model forms stays finite in float32 on the GPU and in double on the CPU reference: squared
// distances stay below 1e14, one light's term below 1e18 (float's largest is 3.4e38), and a
// shadow ray's transmittance (a product over every surface it crosses) at most 1.
inline constexpr double kMaxCoordinate = 1e6;     // |component| of every point and vector
inline constexpr double kMinRadius = 1e-6;        // a sphere's radius, a cone's larger radius
inline constexpr double kMaxColour = 1e6;         // colours and intensities (each component)
inline constexpr double kMaxCoefficient = 1e6;    // ka, kd, ks
inline constexpr double kMaxExponent = 1e6;       // the Phong exponent n
inline constexpr double kMaxAttenuation = 1e6;    // each of a0, a1, a2
inline constexpr double kMinIor = 1e-3, kMaxIor = 1e3;
// The most primitives (spheres, triangles, cones, planes) one scene may hold, its includes and
// meshes merged: about 5 GiB of triangles in the model, three times the largest scene measured
// (docs/large-scenes.md), below what a BVH reference addresses (gpu::kBvhMaxFirst).
inline constexpr std::size_t kMaxScenePrimitives = std::size_t(1) << 25;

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
// A colour or intensity: each component in [0, kMaxColour] (key left empty).
SceneProblem colourProblem(const Vec3& colour);
// A point or vector: each component finite and within +-kMaxCoordinate (key left empty).
SceneProblem coordinateProblem(const Vec3& point);
// The primitives of `scene` (spheres, triangles, cones and planes together).
std::size_t primitiveCount(const Scene& scene);

// The first problem of the whole model, its key a path into the model: "image.width",
// "render.aa.spp", "materials.glass.kt" ("materials[3].kt" when unnamed), "spheres[2].radius",
// "triangles[7].material", "point_lights[0].intensity", "area_lights[1].samples".
SceneProblem sceneProblem(const Scene& scene);

// Throws SceneError "<where>: <key>: <problem>" when sceneProblem finds one.
void requireValidScene(const Scene& scene, const std::string& where);

}  // namespace eclair
