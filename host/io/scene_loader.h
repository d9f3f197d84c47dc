// scene_loader.h — reads a JSON scene (docs/scene-format.md) into a validated Scene.
#pragma once

#include <string>
#include <string_view>

#include "scene/scene.h"

namespace eclair {

// Loads and validates the scene file at `path`. Throws SceneError naming the file and the JSON
// path (or line and column for malformed JSON) of the first problem.
Scene loadScene(const std::string& path);

// Parses scene text; `sourceName` is used in messages and as Scene::sourcePath.
Scene parseSceneJson(std::string_view text, const std::string& sourceName);

}  // namespace eclair
