#include "scene/scene_overrides.h"

#include <string>

#include "scene/scene_validation.h"

namespace eclair {

void SceneOverrides::setAntialiasing(const Antialiasing& aa) {
    aaMode = aa.mode;
    spp = aa.spp;
    threshold = aa.threshold;
    baseSpp = aa.baseSpp;
    maxSpp = aa.maxSpp;
    sweepUps = aa.sweepUps;
    seed = aa.seed;
}

void applyOverrides(Scene& scene, const SceneOverrides& o) {
    if (o.width) scene.width = *o.width;
    if (o.height) scene.height = *o.height;
    if (o.maxDepth) scene.render.maxDepth = *o.maxDepth;
    if (o.shadows) scene.render.shadows = *o.shadows;
    Antialiasing& aa = scene.render.aa;
    if (o.aaMode) aa.mode = *o.aaMode;
    if (o.spp) aa.spp = *o.spp;
    if (o.threshold) aa.threshold = *o.threshold;
    if (o.baseSpp) aa.baseSpp = *o.baseSpp;
    if (o.maxSpp) aa.maxSpp = *o.maxSpp;
    if (o.sweepUps) aa.sweepUps = *o.sweepUps;
    if (o.seed) aa.seed = *o.seed;
    requireValidScene(scene, (scene.sourcePath.empty() ? "scene" : scene.sourcePath) + " with the overrides");
}

Scene withOverrides(Scene scene, const SceneOverrides& overrides) {
    applyOverrides(scene, overrides);
    return scene;
}

}  // namespace eclair
