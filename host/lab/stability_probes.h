// stability_probes.h — the stability cases that read more than colours: each pixel's camera
// ray, hit distance, hit point and ray-tree path signature (GpuRenderOptions::probe on the
// Vulkan backend; the reference's own double rays and CpuRenderer::pixelSignatures), measured
// against exact long-double answers or against each other. Used by stability_suite.cpp.
#pragma once

#include <functional>

#include "scene/render_result.h"
#include "scene/scene.h"
#include "vulkan/gpu_renderer.h"

namespace eclair {

// A backend with fixed options, as the cases call it: a scene in, an image and counts out.
using SceneRender = std::function<RenderResult(const Scene&)>;

// The camera ray through pixel (x, y)'s centre, exactly as the model defines it, in double
// (CameraBasis::direction, as the CPU reference traces it).
Vec3 cameraDirection(const Scene& scene, int x, int y);

// Ambient only, Sd = 1: a pixel shows Sd exactly where the surface is hit.
Material emitting();

// Lambert only, kd = 1, Sd = 1.
Material matte();

// One emitting sphere, a camera, no lights, depth 0, size x size pixels.
Scene sphereScene(const Vec3& centre, double radius, const Camera& camera, int size);

// The far-sphere view of S1/S2 (docs/stability.md): a unit sphere at the origin D radii from the
// camera, filling a 101 x 101 image, where a naive quadratic loses the silhouette.
Scene farSphereScene(double distance);

// A metric on both backends; -1 where a backend did not run.
struct BackendPair {
    double vulkan = -1;
    double cpu = -1;
};

// S17's view: one emitting open cone (`tapered`: radii 1.3 r and 0.4 r, else a cylinder of radius
// r) along 8 r of a tilted axis through `centre`, seen side-on from D = ratio x r away by a
// 101 x 101 camera 3.2 r wide, so the rims lie outside the view; r = 1.
Scene thinConeScene(double ratio, const Vec3& centre, bool tapered);

// S17: % of pixels whose hit/miss on that scene's cone differs from the exact (long double)
// answer for the ray the backend traced (the GPU's float ray and float cone from its probe, the
// reference's double ray), pixels within 1e-5 r of a silhouette or rim left out.
BackendPair thinConeMisclassified(GpuRenderer* gpu, const Scene& cone, const GpuRenderOptions& options = {});

// S2: a scene of one sphere (sphereScene: the far view, a camera inside, rays from just inside
// the surface): the largest relative error of the closest-hit distance over the pixels both the
// exact answer and the backend hit, each backend against the exact root for the ray it traced
// (the GPU's float ray from its probe, the reference's double ray). `gpu` null: reference only.
BackendPair sphereDistanceError(GpuRenderer* gpu, const Scene& sphere, const GpuRenderOptions& options = {});

// S3: a ground sphere of radius R with its top at y = 0, a camera 1 above it looking at ground
// points 0.5, 2, 10 and 100 away: the largest distance of a hit point from the surface, in
// float ulps of R.
BackendPair groundHeightError(GpuRenderer* gpu, double radius, const GpuRenderOptions& options = {});

// % of pixels whose path signature differs between the Vulkan backend and the reference.
double signatureFlips(GpuRenderer& gpu, const Scene& scene);

// S13: glass spheres seen from outside and from inside (entering, exiting, total internal
// reflection, depth 6): % of pixels whose path signature differs from the reference's.
double glassSignatureFlips(GpuRenderer& gpu);

// S15: diffuse, mirror and two glass spheres, a plane and a point light (docs/stability.md)
// translated by `offset`, traced to `maxDepth`: % of pixels whose path signature differs.
double pathFlips(GpuRenderer& gpu, double offset, int maxDepth);

// S9: tiny axis-aligned triangles (flat leaf boxes), one per pixel, each pixel's camera ray aimed
// exactly at a corner or an edge midpoint of its triangle, everything translated by `offset`:
// % of the pixels the brute-force render hits that the BVH render misses (node-test false
// misses; both renders use the same primitive test).
double nodeFalseMisses(const SceneRender& bvh, const SceneRender& bruteForce, double offset);

}  // namespace eclair
