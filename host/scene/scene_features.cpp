#include "scene/scene_features.h"

#include <algorithm>

namespace eclair {

SceneFeatures deriveFeatures(const Scene& scene) {
    const bool secondary = scene.render.maxDepth >= 1;
    const Vec3 unattenuated{1.0, 0.0, 0.0};
    auto anyMaterial = [&](auto predicate) {
        return std::any_of(scene.materials.begin(), scene.materials.end(), predicate);
    };

    SceneFeatures f;
    f.pointLights = !scene.pointLights.empty();
    f.areaLights = !scene.areaLights.empty();
    f.spheres = !scene.spheres.empty();
    f.triangles = !scene.triangles.empty();
    f.cones = !scene.cones.empty();
    f.planes = !scene.planes.empty();
    f.smoothNormals = std::any_of(scene.triangles.begin(), scene.triangles.end(),
                                  [](const Triangle& t) { return t.smooth; });
    f.shadows = scene.render.shadows && (f.pointLights || f.areaLights) &&
                (f.spheres || f.triangles || f.cones || f.planes);
    f.transparentShadows = f.shadows && anyMaterial([](const Material& m) { return m.kt > 0.0; });
    f.reflection = secondary && anyMaterial([](const Material& m) { return m.kr > 0.0; });
    f.refraction = secondary && anyMaterial([](const Material& m) { return m.kt > 0.0; });
    f.lightAttenuation =
        std::any_of(scene.pointLights.begin(), scene.pointLights.end(),
                    [&](const PointLight& l) { return l.attenuation != unattenuated; }) ||
        std::any_of(scene.areaLights.begin(), scene.areaLights.end(),
                    [&](const AreaLight& l) { return l.attenuation != unattenuated; });
    f.rayAttenuation = (f.reflection || f.refraction) && scene.render.rayAttenuation != unattenuated;
    f.fresnel = anyMaterial([](const Material& m) { return m.fresnel; });
    f.specular = anyMaterial([](const Material& m) { return m.ks > 0.0 || m.fresnel; });
    return f;
}

SceneFeatures SceneFeatures::all() {
    return {true, true, true, true, true, true, true, true, true, true, true, true, true, true, true};
}

std::string SceneFeatures::describe() const {
    std::string out;
    auto add = [&](bool on, const char* name) {
        if (!on) return;
        if (!out.empty()) out += ' ';
        out += name;
    };
    add(pointLights, "point-lights");
    add(areaLights, "area-lights");
    add(shadows, "shadows");
    add(transparentShadows, "transparent-shadows");
    add(specular, "specular");
    add(fresnel, "fresnel");
    add(lightAttenuation, "light-attenuation");
    add(reflection, "reflection");
    add(refraction, "refraction");
    add(rayAttenuation, "ray-attenuation");
    add(spheres, "spheres");
    add(triangles, "triangles");
    add(smoothNormals, "smooth-normals");
    add(cones, "cones");
    add(planes, "planes");
    return out.empty() ? "ambient-only" : out;
}

unsigned stackSizeFor(int maxDepth) { return static_cast<unsigned>(std::max(0, maxDepth)) + 1u; }

}  // namespace eclair
