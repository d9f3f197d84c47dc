// errors.h — the error types main() maps to exit codes.
#pragma once

#include <iostream>
#include <stdexcept>
#include <string>

namespace eclair {

// `text` with each control byte (below 0x20, and 0x7f) written as \xNN: a message that quotes file
// content is then never cut short at a NUL nor broken by a carriage return. Idempotent.
inline std::string escapeControlBytes(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte != 0x7f) {
            out += c;
            continue;
        }
        const char* hex = "0123456789abcdef";
        out += "\\x";
        out += hex[byte >> 4];
        out += hex[byte & 15];
    }
    return out;
}

// Bad user input: a scene file, a key in it, or a command-line value. The message names the
// file and the JSON path or line, e.g. "scenes/a.json: objects[2].radius: must be > 0 (got -1)".
// Control bytes in the message are escaped (escapeControlBytes).
struct SceneError : std::runtime_error {
    explicit SceneError(const std::string& message) : std::runtime_error(escapeControlBytes(message)) {}
};

// A request that cannot be met on this machine: an unknown device, a tree deeper than the
// shader's stack. Never answered by a silent fallback.
struct UnsupportedError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A call into the GPU API failed (VulkanError names the call and its result).
struct DeviceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Broken internal invariant; always checked, also in release builds.
inline void ensure(bool condition, const char* what) {
    if (!condition) throw std::logic_error(std::string("internal error: ") + what);
}

// Prints `e` as "<program>: <kind>: <message>" on stderr and returns the exit status both
// executables document: 1 bad input, 2 a failed Vulkan call, 3 an unsupported request, 4 an
// internal error.
inline int reportError(const char* program, const std::exception& e) {
    int code = 4;
    const char* kind = "internal error";
    if (dynamic_cast<const SceneError*>(&e)) code = 1, kind = "error";
    else if (dynamic_cast<const DeviceError*>(&e)) code = 2, kind = "Vulkan error";
    else if (dynamic_cast<const UnsupportedError*>(&e)) code = 3, kind = "unsupported";
    std::cerr << program << ": " << kind << ": " << e.what() << "\n";
    return code;
}

}  // namespace eclair
