// cpu_pixel_sampling.cpp — the CPU reference's antialiasing: one ray per pixel centre, uniform
// supersampling, and adaptive refinement, written from docs/antialiasing.md independently of the
// shaders (the same rules, its own code, double precision).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "cpu/cpu_renderer.h"
#include "scene/antialiasing.h"
#include "scene/pixel_sampler.h"
#include "scene/srgb.h"
#include "scene/thin_features.h"

namespace eclair {
namespace {

Vec3 clamp01(const Vec3& c) { return glm::clamp(c, Vec3(0.0), Vec3(1.0)); }

Vec3 srgb(const Vec3& c) { return {linearToSrgb(c.x), linearToSrgb(c.y), linearToSrgb(c.z)}; }

// One pixel's samples so far.
struct PixelState {
    Vec3 sum{0.0};
    int count = 0;
    Vec3 srgbSum{0.0}, srgbSquares{0.0};  // of the samples' sRGB encodings
    std::uint32_t hash = 0;  // of sample 0
    bool mismatch = false;   // some sample's hash differs from sample 0's
    bool dense = false;      // in a dense block: refined to denseSpp at most
    bool thin = false;       // may show a thin feature (thin_features.h): refined to kThinFeatureSpp at least
    int level = 0;           // highest refinement level this pixel was listed for
    int stepCap = 0;         // stepped refinement: the samples its next level stops at (0: none)

    Vec3 srgbMean() const { return srgb(sum / double(std::max(count, 1))); }
};

}  // namespace

template <typename Body>
void CpuRenderer::forEachIndex(std::size_t count, RayCounts& rays, Body&& body, const Pass& pass) const {
    std::atomic<std::size_t> next{0};
    std::vector<Tally> perThread(threads_);
    const bool reporting = pass.progress && *pass.progress;
    // With a progress callback: indices done and rays traced, published by the workers after
    // each index, read by this thread while it waits for them.
    std::atomic<std::size_t> done{0};
    std::atomic<std::uint64_t> camera{0}, traced{0};
    std::mutex mutex;
    std::condition_variable finished;
    unsigned running = threads_;
    auto worker = [&](unsigned id) {
        Tally& tally = perThread[id];
        for (std::size_t i = next++; i < count; i = next++) {
            const RayCounts before = tally.counts;
            body(i, tally);
            if (reporting) {
                camera += tally.counts.camera - before.camera;
                traced += tally.counts.total() - before.total();
                ++done;
            }
        }
        std::lock_guard lock(mutex);
        if (--running == 0) finished.notify_one();
    };
    auto report = [&](double passFraction) {
        (*pass.progress)(RenderProgress{.pass = pass.index,
                                        .passes = pass.count,
                                        .passFraction = passFraction,
                                        .samples = rays.camera + camera.load(),
                                        .rays = rays.total() + traced.load()});
    };
    std::vector<std::jthread> pool;
    for (unsigned i = 0; i < threads_; ++i) pool.emplace_back(worker, i);
    if (reporting) {
        for (;;) {
            std::unique_lock lock(mutex);
            if (finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return running == 0; })) break;
            lock.unlock();
            report(count ? double(done.load()) / double(count) : 1.0);
        }
        report(1.0);
    }
    pool.clear();  // joins
    for (const Tally& t : perThread) rays += t.counts;
}

Vec3 CpuRenderer::shadeSample(double fx, double fy, bool clamped, Tally& tally, PixelLayerSums* sums) const {
    if (!sums) {
        Vec3 c = traceSample(fx, fy, tally);
        return clamped ? clamp01(c) : c;
    }
    SampleTerms terms;
    tally.terms = &terms;
    const Vec3 c = traceSample(fx, fy, tally);
    tally.terms = nullptr;
    const Vec3 out = clamped ? clamp01(c) : c;
    // The terms are non-negative: a channel clamped down scales them all by the same factor.
    Vec3 scale(1.0);
    for (int k = 0; k < 3; ++k) {
        if (out[k] != c[k] && c[k] > 0.0) scale[k] = out[k] / c[k];
    }
    for (int i = 0; i < kTermLayerCount; ++i) sums->term[i] += scale * terms.term[i];
    ++sums->samples;
    if (terms.hit) {
        ++sums->hits;
        sums->depth += terms.depth;
        sums->normal += terms.normal;
        sums->albedo += terms.albedo;
    }
    return out;
}

void CpuRenderer::renderCentres(RenderResult& result, const RenderProgressCallback& progress, LayerSums* sums) const {
    const PixelWindow& w = result.window;
    forEachIndex(std::size_t(w.height()), result.rays, [&](std::size_t row, Tally& tally) {
        const int y = w.y0 + int(row);
        for (int x = w.x0; x < w.x1; ++x) {
            PixelLayerSums* pixel = sums ? &(*sums)[row * std::size_t(w.width()) + std::size_t(x - w.x0)] : nullptr;
            result.image.at(x - w.x0, int(row)) = glm::vec3(shadeSample(x + 0.5, y + 0.5, false, tally, pixel));
        }
    }, {&progress});
}

std::vector<std::uint32_t> CpuRenderer::pixelSignatures() const {
    std::vector<std::uint32_t> signatures(std::size_t(scene_.width) * std::size_t(scene_.height));
    RayCounts rays;
    forEachIndex(std::size_t(scene_.height), rays, [&](std::size_t row, Tally& tally) {
        for (int x = 0; x < scene_.width; ++x) {
            tally.signature = 0;
            tracePixel(x, int(row), tally);
            signatures[row * std::size_t(scene_.width) + std::size_t(x)] = tally.signature;
        }
    });
    return signatures;
}

void CpuRenderer::renderUniform(RenderResult& result, const RenderProgressCallback& progress, LayerSums* sums) const {
    const Antialiasing& aa = scene_.render.aa;
    const PixelWindow& w = result.window;
    forEachIndex(std::size_t(w.height()), result.rays, [&](std::size_t row, Tally& tally) {
        const int y = w.y0 + int(row);
        for (int x = w.x0; x < w.x1; ++x) {
            Vec3 sum(0.0);
            PixelLayerSums* pixel = sums ? &(*sums)[row * std::size_t(w.width()) + std::size_t(x - w.x0)] : nullptr;
            for (int s = 0; s < aa.spp; ++s) {
                glm::dvec2 o = sampleOffset(std::uint32_t(x), std::uint32_t(y), std::uint32_t(s), aa.seed);
                sum += shadeSample(x + o.x, y + o.y, true, tally, pixel);
            }
            result.image.at(x - w.x0, int(row)) = glm::vec3(sum / double(aa.spp));
        }
    }, {&progress});
}

// Breadth-first refinement (docs/antialiasing.md): a base pass, then levels that bring listed
// pixels to baseSpp * 4^k samples. Pixels disagree when their sRGB means differ by more than the
// threshold in a channel or their first samples' hashes differ; a pixel is uncertain while the
// standard error of its sRGB mean exceeds half the threshold in a channel. After the base pass a
// pixel is listed when it is uncertain, its samples' hashes differ, or it disagrees with one of
// its 8 neighbours; after each level, a refined pixel is listed again while it is uncertain (and
// below the next target), and so are the neighbours it now disagrees with that were never
// refined, or, when its samples' hashes differ, were refined at an earlier level. A window is
// refined over its region (the window grown by adaptiveHalo), pixels outside which count as
// outside the image. Dense blocks (render_limits.h): after the base pass, an 8 x 8 block of the
// image grid with at least kDenseBlockListed listed pixels (counted inside the region) has all
// its pixels listed, and refined as any other listed pixel but to denseSpp samples at most.
// Stepped refinement (render_limits.h): a pixel listed again after a level of its own whose
// samples agree (one ray tree, standard error at most threshold / kStepDivisor) is refined to
// twice its samples in that level.
// Thin features (thin_features.h, render_limits.h): the pixels that may show a primitive
// narrower than half the base samples' spacing are listed after the base pass, and again after
// each level while they have fewer than kThinFeatureSpp samples.
void CpuRenderer::renderAdaptive(RenderResult& result, const RenderProgressCallback& progress, LayerSums* sums) const {
    const Antialiasing& aa = scene_.render.aa;
    const int w = scene_.width, h = scene_.height;
    const PixelWindow& window = result.window;
    const PixelWindow region = grownWindow(window, adaptiveHalo(aa), w, h);
    std::vector<PixelState> pixels(std::size_t(w) * std::size_t(h));
    auto at = [&](int x, int y) -> PixelState& { return pixels[std::size_t(y) * std::size_t(w) + std::size_t(x)]; };
    auto addSamples = [&](int x, int y, int target, Tally& tally) {
        PixelState& p = at(x, y);
        for (int s = p.count; s < target; ++s) {
            glm::dvec2 o = sampleOffset(std::uint32_t(x), std::uint32_t(y), std::uint32_t(s), aa.seed);
            tally.hash = 0;
            const bool inWindow = x >= window.x0 && x < window.x1 && y >= window.y0 && y < window.y1;
            PixelLayerSums* pixel = sums && inWindow
                ? &(*sums)[std::size_t(y - window.y0) * std::size_t(window.width()) + std::size_t(x - window.x0)] : nullptr;
            Vec3 c = shadeSample(x + o.x, y + o.y, true, tally, pixel);
            p.sum += c;
            Vec3 e = srgb(c);
            p.srgbSum += e;
            p.srgbSquares += e * e;
            if (s == 0) p.hash = tally.hash;
            else if (tally.hash != p.hash) p.mismatch = true;
        }
        p.count = std::max(p.count, target);
    };
    // The squared standard error of the pixel's sRGB mean in its noisiest channel (0 below 2 samples).
    auto squaredError = [&](const PixelState& p) {
        if (p.count < 2) return 0.0;
        const double n = double(p.count);
        const Vec3 mean = p.srgbSum / n;
        const Vec3 variance = glm::max(Vec3(0.0), (p.srgbSquares - p.srgbSum * mean) / (n - 1.0));
        const Vec3 squared = variance / n;
        return std::max({squared.x, squared.y, squared.z});
    };
    // The standard error above half the threshold in some channel.
    auto uncertain = [&](const PixelState& p) { return squaredError(p) > 0.25 * aa.threshold * aa.threshold; };
    // One ray tree, and the standard error within threshold / kStepDivisor in every channel.
    const double agreeBound = aa.threshold / double(gpu::kStepDivisor);
    auto samplesAgree = [&](const PixelState& p) { return !p.mismatch && squaredError(p) <= agreeBound * agreeBound; };
    auto disagree = [&](const PixelState& a, const PixelState& b) {
        Vec3 d = glm::abs(a.srgbMean() - b.srgbMean());
        return a.hash != b.hash || std::max({d.x, d.y, d.z}) > aa.threshold;
    };
    auto forNeighbours = [&](int x, int y, auto&& f) {
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                int qx = x + dx, qy = y + dy;
                if ((dx == 0 && dy == 0) || qx < region.x0 || qy < region.y0 || qx >= region.x1 || qy >= region.y1) continue;
                f(qx, qy);
            }
        }
    };

    const int levels = adaptiveLevels(aa);
    forEachIndex(std::size_t(region.height()), result.rays, [&](std::size_t row, Tally& tally) {
        const int y = region.y0 + int(row);
        for (int x = region.x0; x < region.x1; ++x) addSamples(x, y, aa.baseSpp, tally);
    }, {&progress, 0, levels + 1});

    // Lists hold pixels in the order they were found; each pixel's result depends only on its
    // own samples, so the order does not matter.
    std::vector<std::pair<int, int>> list;
    const int denseSpp = adaptiveDenseSpp(aa);
    auto enlist = [&](int x, int y, int level, std::vector<std::pair<int, int>>& into) {
        PixelState& p = at(x, y);
        if (p.level >= level || (p.dense && p.count >= denseSpp)) return;
        p.stepCap = aa.steppedRefinement && p.level > 0 && samplesAgree(p) ? 2 * p.count : 0;
        p.level = level;
        into.emplace_back(x, y);
    };
    // Pixels that may show a primitive narrower than the base samples' spacing (thin_features.h).
    if (aa.thinFeatures) {
        for (const PixelSpan& s : thinFeaturePixels(scene_, region, aa.baseSpp)) {
            for (int x = s.x0; x < s.x1; ++x) at(x, s.y).thin = true;
            result.adaptiveThinFeaturePixels += std::uint64_t(s.x1 - s.x0);
        }
    }
    for (int y = region.y0; y < region.y1; ++y) {
        for (int x = region.x0; x < region.x1; ++x) {
            const PixelState& self = at(x, y);
            bool refine = uncertain(self) || self.mismatch || self.thin;
            forNeighbours(x, y, [&](int qx, int qy) {
                refine = refine || disagree(self, at(qx, qy));
            });
            if (refine) enlist(x, y, 1, list);
        }
    }
    if (denseSpp > 0) {
        const int b = kDenseBlock;
        for (int by = region.y0 / b * b; by < region.y1; by += b) {
            for (int bx = region.x0 / b * b; bx < region.x1; bx += b) {
                const int x0 = std::max(bx, region.x0), x1 = std::min(bx + b, region.x1);
                const int y0 = std::max(by, region.y0), y1 = std::min(by + b, region.y1);
                int listed = 0;
                for (int y = y0; y < y1; ++y) {
                    for (int x = x0; x < x1; ++x) listed += at(x, y).level == 1;
                }
                if (listed < kDenseBlockListed) continue;
                ++result.adaptiveDenseBlocks;
                for (int y = y0; y < y1; ++y) {
                    for (int x = x0; x < x1; ++x) {
                        at(x, y).dense = true;
                        enlist(x, y, 1, list);
                    }
                }
            }
        }
    }
    for (int k = 1; k <= levels; ++k) {
        result.adaptiveLevelPixels.push_back(list.size());
        const int target = adaptiveTarget(aa, k);
        forEachIndex(list.size(), result.rays, [&](std::size_t i, Tally& tally) {
            const PixelState& p = at(list[i].first, list[i].second);
            int to = p.dense ? std::min(target, denseSpp) : target;
            if (p.stepCap > 0) to = std::min(to, p.stepCap);
            addSamples(list[i].first, list[i].second, to, tally);
        }, {&progress, k, levels + 1});
        if (k == levels) break;
        std::vector<std::pair<int, int>> nextList;
        for (auto [x, y] : list) {
            const PixelState& self = at(x, y);
            // On while uncertain (a thin feature's pixel: also while below kThinFeatureSpp), to the
            // next level's target (a dense pixel: to denseSpp at most).
            const int levelTarget = adaptiveTarget(aa, k + 1);
            const int next = self.dense ? std::min(levelTarget, denseSpp) : levelTarget;
            if ((uncertain(self) || (self.thin && self.count < gpu::kThinFeatureSpp)) && self.count < next) {
                enlist(x, y, k + 1, nextList);
            }
            // Never-refined neighbours on any disagreement; earlier-refined ones only when this
            // pixel holds a discontinuity (a feature their samples may have missed, not a gradient).
            forNeighbours(x, y, [&](int qx, int qy) {
                const int level = at(qx, qy).level;
                if ((level == 0 || (self.mismatch && level < k)) && disagree(self, at(qx, qy))) {
                    enlist(qx, qy, k + 1, nextList);
                }
            });
        }
        list = std::move(nextList);
    }
    for (int y = window.y0; y < window.y1; ++y) {
        for (int x = window.x0; x < window.x1; ++x) {
            result.image.at(x - window.x0, y - window.y0) = glm::vec3(at(x, y).sum / double(at(x, y).count));
        }
    }
}

}  // namespace eclair
