// nff_fuzz.cpp — libFuzzer target: NFF text through the NFF reader, then the oracle of
// fuzz_oracle.h.
#include "fuzz_oracle.h"
#include "io/nff_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return eclair::fuzz::runTarget(data, size, [](std::string_view text) { return eclair::parseNff(text, "fuzz.nff"); });
}
