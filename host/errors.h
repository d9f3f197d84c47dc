// errors.h — the error types main() maps to exit codes.
#pragma once

#include <stdexcept>
#include <string>

namespace eclair {

// Bad user input: a scene file, a key in it, or a command-line value. The message names the
// file and the JSON path or line, e.g. "scenes/a.json: objects[2].radius: must be > 0 (got -1)".
struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A request that cannot be met on this machine: an unknown device, a tree deeper than the
// shader's stack. Never answered by a silent fallback.
struct UnsupportedError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Broken internal invariant; always checked, also in release builds.
inline void ensure(bool condition, const char* what) {
    if (!condition) throw std::logic_error(std::string("internal error: ") + what);
}

}  // namespace eclair
