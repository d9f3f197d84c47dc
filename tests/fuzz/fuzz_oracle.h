// fuzz_oracle.h — what every fuzz target asks of a scene its reader accepted: a BVH over its
// primitives that keeps every builder invariant, and a tiny render on the CPU reference (4 x 4,
// ray-tree depth at most 2) that finishes with finite pixels. A broken expectation prints what
// broke and aborts, which libFuzzer reports as a crash and saves the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>

#include "scene/scene.h"

namespace eclair::fuzz {

// Runs `load` on the input; a SceneError or UnsupportedError is a clean rejection, any other
// exception a defect. An accepted scene goes through checkAcceptedScene.
int runTarget(const std::uint8_t* data, std::size_t size, const std::function<Scene(std::string_view)>& load);

// The checks of an accepted scene: the BVH keeps the builder's invariants, and a 4 x 4 render on
// the CPU reference (depth <= 2) has only finite pixels. A failure aborts (a libFuzzer crash).
void checkAcceptedScene(const Scene& scene);

// Where relative includes and meshes in fuzzed scenes resolve: the source tree's scenes/.
const char* scenesFolder();

}  // namespace eclair::fuzz
