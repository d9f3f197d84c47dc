// scene_loader.h — reads a scene file (docs/scene-format.md) into a validated Scene.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "io/text_file.h"
#include "scene/scene.h"

namespace eclair {

// Limits of one load (docs/scene-format.md, "Limits"): how deep includes nest, and how many files
// (the scene, its includes and meshes, each counted every time it is read) one load reads, so that
// files including each other several times cannot multiply the work (8 files each including the
// next 10 times would otherwise read 10^8 files).
inline constexpr int kMaxIncludeDepth = 8;
inline constexpr std::size_t kMaxSceneFiles = 1024;

// Loads the scene file at `path` (.json, .nff or .obj) and validates the model it makes
// (sceneProblem, scene/scene_validation.h). Throws SceneError naming the file and the JSON path
// or the line (line and column for malformed JSON) of the first problem, or, for what only the
// whole model shows (a mesh scaled to zero area), the model's key ("triangles[4].vertices").
// `maxBytes` caps the bytes the load reads, every file together (io/text_file.h, kMaxLoadBytes),
// checked before each file is read.
Scene loadScene(const std::string& path, std::uint64_t maxBytes = kMaxLoadBytes);

// Parses and validates JSON scene text; `sourceName` is used in messages and as Scene::sourcePath.
Scene parseSceneJson(std::string_view text, const std::string& sourceName);

}  // namespace eclair
