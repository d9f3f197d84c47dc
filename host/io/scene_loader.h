// scene_loader.h — reads a scene file (docs/scene-format.md) into a validated Scene.
#pragma once

#include <string>
#include <string_view>

#include "scene/scene.h"

namespace eclair {

// Loads the scene file at `path` (.json, .nff or .obj) and validates the model it makes
// (sceneProblem, scene/scene_validation.h). Throws SceneError naming the file and the JSON path
// or the line (line and column for malformed JSON) of the first problem, or, for what only the
// whole model shows (a mesh scaled to zero area), the model's key ("triangles[4].vertices").
Scene loadScene(const std::string& path);

// Parses and validates JSON scene text; `sourceName` is used in messages and as Scene::sourcePath.
Scene parseSceneJson(std::string_view text, const std::string& sourceName);

}  // namespace eclair
