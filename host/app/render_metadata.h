// render_metadata.h — the metadata `eclair render` writes into its output file (PNG text chunks,
// EXR attributes): Eclair's version, the scene, the device, the antialiasing settings, samples
// per pixel, the render time, the rays by kind and the encoding.
#pragma once

#include "app/render_report.h"
#include "io/image_encoding.h"
#include "scene/image_file.h"

namespace eclair {

// Keys, in this order: Software, eclair.version, eclair.git_revision, eclair.scene, eclair.backend,
// eclair.device, eclair.size, eclair.aa, eclair.spp, eclair.render_seconds, eclair.rays.camera,
// .shadow, .reflected, .refracted, .total, eclair.transfer (PNG only), eclair.exposure.
ImageMetadata renderMetadata(const Scene& scene, const RenderResult& result, const RenderDevice& device,
                             const ImageEncoding& encoding, bool png);

}  // namespace eclair
