#include "app/output_encoding.h"

#include "io/image_io.h"
#include "scene/errors.h"

namespace eclair {

ImageEncoding outputEncoding(const RenderOptions& o, const Scene& scene) {
    const ImageFormat format = imageFormatFor(o.outputPath);
    ImageEncoding encoding{.exposure = o.exposure, .transfer = o.transfer.value_or(scene.transfer)};
    const std::string depth = o.bitDepth ? "--bit-depth " + std::to_string(*o.bitDepth) + ": " : "";
    const std::string name = o.outputPath;
    switch (format) {
        case ImageFormat::Png:
            if (o.bitDepth && *o.bitDepth != 8 && *o.bitDepth != 16) {
                throw SceneError(depth + name + ": PNG files hold 8 or 16 bits per channel");
            }
            encoding.pngBits = o.bitDepth.value_or(8);
            return encoding;
        case ImageFormat::Exr:
            if (o.bitDepth && *o.bitDepth != 16 && *o.bitDepth != 32) {
                throw SceneError(depth + name + ": EXR files hold 16-bit half or 32-bit float channels");
            }
            encoding.exrPixels = o.bitDepth.value_or(16) == 32 ? ExrPixels::Float : ExrPixels::Half;
            break;
        case ImageFormat::Pfm:
            if (o.bitDepth && *o.bitDepth != 32) throw SceneError(depth + name + ": PFM files hold 32-bit floats");
            break;
        case ImageFormat::Hdr:
            if (o.bitDepth) throw SceneError(depth + name + ": HDR files are RGBE (8-bit mantissas, one shared exponent), with no depth to choose");
            break;
    }
    if (o.transfer) {
        throw SceneError(std::string("--transfer ") + transferName(*o.transfer) + ": " + name +
                         ": float formats store linear values; --transfer applies to PNG");
    }
    return encoding;
}

}  // namespace eclair
