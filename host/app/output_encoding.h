// output_encoding.h — how `eclair render` encodes its output file: --bit-depth checked against
// the format of OUT's extension, --exposure, and --transfer or else the scene's image.transfer.
#pragma once

#include "app/cli_options.h"
#include "io/image_encoding.h"
#include "scene/scene.h"

namespace eclair {

// Throws SceneError naming the flag for a bit depth the format does not have (PNG: 8 or 16;
// EXR: 16 half or 32 float; PFM: 32; HDR: none to choose) or --transfer with a float format.
ImageEncoding outputEncoding(const RenderOptions& options, const Scene& scene);

}  // namespace eclair
