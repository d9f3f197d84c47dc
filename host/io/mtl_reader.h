// mtl_reader.h — Wavefront MTL material libraries into Eclair materials, with the mapping in
// docs/scene-format.md: Kd -> Sd with kd 1, Ks -> Ss with ks 1, Ns -> n, Ka's largest component
// -> ka, Ni -> ior; d/Tr -> kt and Ks -> kr only where illum asks for ray tracing.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace eclair {

// The materials of `text` in file order. Texture maps and statements Eclair has no use for are
// ignored. Throws SceneError "source:line: problem" for bad numbers, properties before any
// newmtl, and illum models outside 0-9.
std::vector<Material> parseMtl(std::string_view text, const std::string& source);

}  // namespace eclair
