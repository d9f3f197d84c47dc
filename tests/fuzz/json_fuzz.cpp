// json_fuzz.cpp — libFuzzer target: JSON scene text through the loader (includes and meshes
// resolve in scenes/), then the oracle of fuzz_oracle.h.
#include <string>

#include "fuzz_oracle.h"
#include "io/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string source = std::string(eclair::fuzz::scenesFolder()) + "/fuzz-input.json";
    return eclair::fuzz::runTarget(data, size, [](std::string_view text) { return eclair::parseSceneJson(text, source); });
}
