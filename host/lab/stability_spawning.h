// stability_spawning.h — the stability cases that judge where spawned rays start and what
// coordinates the backends work in (docs/stability.md): an occluder 64 float ulps above a
// receiver and a sphere's contact shadow (S6), the spawn offsets in ulps over every spawned ray
// (S5), a glass slab 1e-4 thick (S18) and translation invariance (S19).
#pragma once

#include "lab/stability_probes.h"

namespace eclair {

// S6 (a): a receiver plane under an infinite opaque occluder plane 64 float ulps of max(1, |T|)
// above it (T = offset in every axis), seen by a camera inside the gap, lit from above: % of
// pixels lit (light leaking past the occluder).
double occluderLeaks(const SceneRender& render, double offset);

// S6 (b): a unit sphere resting on a plane, lit from above, seen from low in front, everything
// translated by `offset`: % of the plane's pixels whose lit/shadowed state differs from the exact
// (long double) answer; pixels within 1e-6 of a shadow or silhouette edge left out.
double contactShadowErrors(const SceneRender& render, double offset);

// S18: a 9 x 9 view through a glass slab 1e-4 thick (two planes) at a target plane, translated by
// `offset`: % of pixels whose ray tree is not front face, back face, target (path signatures:
// the reference's own, the GPU's probes). `gpu` null: reference only.
BackendPair thinSlabFlips(GpuRenderer* gpu, double offset, const GpuRenderOptions& options = {});

// S5: how far the GPU's spawned rays (shadow, mirror, refracted) start from their hit points, in
// float ulps of max|P_i|, over every spawned ray of the pixel centres' ray trees: the shares (%)
// within 8 and within 64 ulps (median <= 8 when the first is >= 50 %, p99 <= 64 when the second
// is >= 99 %), and how many were spawned.
struct SpawnOffsetShares {
    double within8 = 0, within64 = 0;
    std::uint64_t spawned = 0;
};
SpawnOffsetShares spawnOffsetShares(GpuRenderer& gpu, Scene scene, const GpuRenderOptions& options = {});

// S19: `scene` against itself translated by `by`. cpu: the largest relative difference of the
// reference's pixels, |a - b| / max(|b|, 1e-3) per channel, at pixels that are not on an edge
// (a pixel whose path signature differs from a neighbour's); vulkan: % of pixels off by more than
// 1/255 between the two GPU images. `gpu` null: reference only.
BackendPair translationDrift(GpuRenderer* gpu, const Scene& scene, const Vec3& by, const GpuRenderOptions& options = {});

}  // namespace eclair
