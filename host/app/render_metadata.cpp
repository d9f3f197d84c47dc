#include "app/render_metadata.h"

#include "app/number_text.h"
#include "cli/build_version.h"
#include "scene/antialiasing.h"

namespace eclair {
namespace {

std::string number(double v) { return numberText(v); }

std::string antialiasingText(const Antialiasing& aa) {
    switch (aa.mode) {
        case AaMode::None: return "none";
        case AaMode::Uniform: return "uniform, spp " + std::to_string(aa.spp) + ", seed " + std::to_string(aa.seed);
        case AaMode::Adaptive:
            return "adaptive, base_spp " + std::to_string(aa.baseSpp) + ", max_spp " + std::to_string(aa.maxSpp) + ", threshold " +
                   number(aa.threshold) + ", sweep_ups " + std::to_string(aa.sweepUps) + ", seed " + std::to_string(aa.seed);
    }
    return "unknown";
}

}  // namespace

ImageMetadata renderMetadata(const Scene& scene, const RenderResult& r, const RenderDevice& d, const ImageEncoding& e, bool png) {
    ImageMetadata m;
    m.set("Software", std::string("Eclair ") + buildVersion());
    m.set("eclair.version", buildVersion());
    m.set("eclair.git_revision", buildRevision());
    m.set("eclair.scene", scene.sourcePath);
    m.set("eclair.backend", d.backend == Backend::Vulkan ? "vulkan" : "cpu");
    m.set("eclair.device", d.name + " (" + d.type + ")");
    m.set("eclair.size", std::to_string(scene.width) + "x" + std::to_string(scene.height));
    m.set("eclair.aa", antialiasingText(scene.render.aa));
    const double pixels = double(scene.width) * double(scene.height);
    m.set("eclair.spp", number(double(r.rays.camera) / pixels));
    m.set("eclair.render_seconds", number(r.renderSeconds));
    m.set("eclair.rays.camera", std::to_string(r.rays.camera));
    m.set("eclair.rays.shadow", std::to_string(r.rays.shadow));
    m.set("eclair.rays.reflected", std::to_string(r.rays.reflected));
    m.set("eclair.rays.refracted", std::to_string(r.rays.refracted));
    m.set("eclair.rays.total", std::to_string(r.rays.total()));
    if (png) m.set("eclair.transfer", transferName(e.transfer));
    m.set("eclair.exposure", number(e.exposure));
    return m;
}

}  // namespace eclair
