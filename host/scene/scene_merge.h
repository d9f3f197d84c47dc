// scene_merge.h — places one loaded scene (an NFF or OBJ file, or another JSON scene) into
// another: geometry transformed, materials appended or overridden, lights optionally taken.
#pragma once

#include <optional>
#include <string>

#include "scene/scene.h"
#include "scene/scene_validation.h"
#include "scene/transform.h"

namespace eclair {

struct MergeOptions {
    Transform transform;
    std::optional<std::uint32_t> material;  // index in the target scene: overrides every part material
    bool lights = false;                    // also take the part's point and area lights
    std::size_t maxPrimitives = kMaxScenePrimitives;  // of target and part together (tests lower it)
};

// Appends `part` to `target`. Throws SceneError (prefixed with `where`) when a sphere or cone
// meets a non-uniform scale, which would no longer be a sphere or cone, or when the two together
// hold more than options.maxPrimitives (checked before anything is copied).
void mergeScene(Scene& target, const Scene& part, const MergeOptions& options, const std::string& where);

}  // namespace eclair
