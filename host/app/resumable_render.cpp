#include "app/resumable_render.h"

#include <algorithm>
#include <csignal>
#include <filesystem>

#include "io/image_io.h"
#include "io/metadata_sidecar.h"
#include "io/piece_file.h"
#include "io/text_file.h"
#include "scene/errors.h"
#include "scene/piece_position.h"

namespace eclair {
namespace {

constexpr const char* kBandsKey = "eclair.resume.bands";

// The manifest: the identity, the full size and the split into bands.
ImageMetadata manifestOf(const ResumableRender& job, int bands) {
    ImageMetadata m = job.identity;
    m.set(kPieceFullSizeKey, std::to_string(job.width) + "," + std::to_string(job.height));
    m.set(kBandsKey, std::to_string(bands));
    return m;
}

// Creates the manifest, or checks the one there against this render's.
void checkManifest(const std::string& path, const ImageMetadata& expected) {
    if (!std::filesystem::exists(path)) {
        const std::string text = metadataJson(expected);
        writeFileAtomically(path, std::vector<std::uint8_t>(text.begin(), text.end()));
        return;
    }
    const ImageMetadata found = parseMetadataJson(readTextFile(path, "resume manifest"), path);
    for (const auto& [key, value] : expected.entries) {
        const std::string there = found.get(key).value_or("(none)");
        if (there != value) {
            throw SceneError(path + ": " + key + " '" + there + "' differs from this render's '" + value +
                             "': the folder holds another render; use another --resume folder or empty it");
        }
    }
}

}  // namespace

RenderResult renderResumable(const ResumableRender& job,
                             const std::function<RenderResult(const PixelWindow&, const RenderProgressCallback&)>& render,
                             const RenderProgressCallback& progress, int& loadedBands) {
    const int bands = std::max(1, (job.height + kResumeBandRows - 1) / kResumeBandRows);
    std::error_code error;
    std::filesystem::create_directories(job.dir, error);
    if (error) throw SceneError("--resume " + job.dir + ": cannot create the folder: " + error.message());
    checkManifest(job.dir + "/manifest.json", manifestOf(job, bands));

    RenderResult total;
    total.device = job.device;
    total.window = wholeImage(job.width, job.height);
    total.image = Image(job.width, job.height);
    loadedBands = 0;
    int written = 0;
    RenderProgress sofar;
    for (int k = 1; k <= bands; ++k) {
        const PixelWindow band = tilePieceWindow(k, bands, job.width, job.height);
        const std::string path = job.dir + "/band-" + std::to_string(k) + "-of-" + std::to_string(bands) + ".exr";
        Image pixels;
        if (std::filesystem::exists(path)) {
            PieceImage piece = readPiece(path);
            const PiecePosition p = piecePositionOf(piece.metadata, path);
            if (p.window != band || p.fullWidth != job.width || p.fullHeight != job.height) {
                throw SceneError(path + ": holds window " + formatWindow(p.window) + ", not band " + formatWindow(band));
            }
            pixels = std::move(piece.image);
            ++loadedBands;
        } else {
            // Each band's progress as its share of the whole image.
            RenderProgressCallback bandProgress;
            if (progress) {
                bandProgress = [&](const RenderProgress& r) {
                    progress(RenderProgress{.pass = 0,
                                            .passes = 1,
                                            .passFraction = (double(k - 1) + r.fraction()) / double(bands),
                                            .samples = sofar.samples + r.samples,
                                            .rays = sofar.rays + r.rays});
                };
            }
            RenderResult r = render(band, bandProgress);
            ImageMetadata m = job.identity;
            m.set("eclair.device", job.device);
            setPiecePosition(m, {job.width, job.height, band});
            writePiece(path, r.image, m);
            addBandCounts(total, r);
            sofar.samples += r.rays.camera;
            sofar.rays += r.rays.total();
            total.renderSeconds += r.renderSeconds;
            total.device = r.device;
            pixels = std::move(r.image);
            if (job.stopAfterBands > 0 && ++written == job.stopAfterBands) {
                std::signal(SIGINT, SIG_DFL);  // as in a terminal, even where the parent ignores it
                std::raise(SIGINT);
            }
        }
        for (int y = band.y0; y < band.y1; ++y) {
            for (int x = band.x0; x < band.x1; ++x) total.image.at(x, y) = pixels.at(x - band.x0, y - band.y0);
        }
    }
    return total;
}

}  // namespace eclair
