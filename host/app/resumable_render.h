// resumable_render.h — `eclair render --resume DIR`: the image rendered as row bands, each a
// window render (bit-identical to the same pixels of the whole image) checkpointed into DIR as
// soon as it is done (band-K-of-N.exr, float, written atomically, with its piece metadata), with a
// manifest (DIR/manifest.json) naming the scene, its fingerprint, the settings and the size. A
// later run with the same DIR loads the bands already there and renders the rest, so a render
// stopped by Ctrl-C, SIGTERM or kill loses at most the band in progress; a manifest of another
// scene, other settings or another split is refused.
#pragma once

#include <functional>
#include <string>

#include "scene/image_file.h"
#include "scene/render_progress.h"
#include "scene/render_result.h"

namespace eclair {

// Rows per checkpointed band: each band pays the renderer's per-render setup once.
inline constexpr int kResumeBandRows = 64;

struct ResumableRender {
    std::string dir;
    ImageMetadata identity;  // scene, scene hash, settings: what a resume must match
    int width = 0, height = 0;
    std::string device;      // recorded in each band's metadata
    // Tests only ($ECLAIR_TEST_RESUME_STOP_AFTER): raise SIGINT after writing this many bands.
    int stopAfterBands = 0;
};

// Renders the bands DIR does not hold yet through render(window, progress) and returns the whole
// image with the rays, levels and times of the bands rendered by this run (the bands loaded are
// counted in `loadedBands`). Throws SceneError naming the manifest or band file on a mismatch.
RenderResult renderResumable(const ResumableRender& job,
                             const std::function<RenderResult(const PixelWindow&, const RenderProgressCallback&)>& render,
                             const RenderProgressCallback& progress, int& loadedBands);

}  // namespace eclair
