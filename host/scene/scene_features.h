// scene_features.h — what of the illumination model a scene actually uses. The Vulkan backend
// specialises its pipeline on this set so that unused features cost nothing at run time.
#pragma once

#include <string>

#include "scene/scene.h"

namespace eclair {

struct SceneFeatures {
    bool shadows = false;             // lights, and render.shadows
    bool transparentShadows = false;  // shadow rays must cross kt > 0 occluders
    bool reflection = false;          // some material has kr > 0 and max_depth >= 1
    bool refraction = false;          // some material has kt > 0 and max_depth >= 1
    bool pointLights = false;
    bool areaLights = false;
    bool lightAttenuation = false;    // some light has attenuation != [1, 0, 0]
    bool rayAttenuation = false;      // render.ray_attenuation != [1, 0, 0] and secondary rays
    bool fresnel = false;             // some material uses W(theta)
    bool specular = false;            // some material has ks > 0 or W(theta)
    bool spheres = false;             // primitive kinds present in the BVH
    bool triangles = false;
    bool cones = false;
    bool smoothNormals = false;       // some triangle interpolates vertex normals
    bool planes = false;              // the scene has (unbounded) planes

    // Every feature on: the unspecialised pipeline.
    static SceneFeatures all();

    // "shadows reflection refraction ..." — the enabled features, for the render summary.
    std::string describe() const;
};

SceneFeatures deriveFeatures(const Scene& scene);

// Entries the shader's pending-ray stack needs for this max_depth: one pending sibling per level
// plus the two children of the deepest node.
unsigned stackSizeFor(int maxDepth);

}  // namespace eclair
