// specialized_spirv.h — a kernel's SPIR-V with its specialization constants frozen to their values
// and the code they switch off removed before the driver sees it (SPIRV-Tools: set the constants'
// defaults, freeze them, fold what depends on them, inline, drop dead branches, functions and
// code). The driver would reach the same program from the unspecialized module and the
// specialization info, but lavapipe parses, inlines and optimises every feature before folding:
// on SPD tetra that is most of a 0.8 s setup. The result is kept under the pipeline cache folder
// in one file per (SPIR-V, values, passes) key, like the pipeline cache files: a damaged or
// mismatched file is ignored with a note and replaced, by rename. Any failure of the optimizer
// falls back to the module as built, with a note; the image is the same either way.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace eclair {

// `spirv` with constant_id i set to values[i] (4 bytes each: a bool as 0 or 1, or a uint) and
// frozen, then dead code removed; nullopt and `problem` when SPIRV-Tools refuses it.
std::optional<std::vector<std::uint32_t>> specializeSpirv(std::span<const std::uint32_t> spirv,
                                                           std::span<const std::uint32_t> values, std::string& problem);

struct SpecializedSpirv {
    std::vector<std::uint32_t> words;  // the module to create: specialized, or `spirv` as given
    bool specialized = false;          // words were frozen and reduced
    bool fromFile = false;             // read from its cache file
    std::vector<std::string> notes;    // why it was not specialized, or its file not used
};

// specializeSpirv's result for (spirv, values), read from or written to `directory` ("": no
// file).
SpecializedSpirv specializedSpirv(std::span<const std::uint32_t> spirv, std::span<const std::uint32_t> values,
                                  const std::string& directory);

// "<directory>/spirv-<16 hex digits of the key>.bin".
std::string specializedSpirvFileName(const std::string& directory, std::span<const std::uint32_t> spirv,
                                     std::span<const std::uint32_t> values);

}  // namespace eclair
