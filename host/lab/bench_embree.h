// bench_embree.h — `eclair-lab bench-embree` (issue 13, target 2): camera and shadow rays on a
// triangle mesh, Eclair on its Vulkan device against Intel Embree 3 on the same CPU threads, same
// camera and image size, measured in one run with the repeats alternated. The fixed per-frame
// cost is removed by rendering two sizes (W x H and 2W x 2H) and dividing the extra rays by the
// extra time; shadow rays by the time a render with them adds to one without. Beside each speed
// its error against the CPU reference: Eclair's images, Embree's hit distances, hit triangles and
// shadow outcomes on a sample of pixels. Without Embree at configure time it says so and exits 0.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene_overrides.h"

namespace eclair {

struct EmbreeBenchOptions {
    std::string scene;         // a triangle mesh (e.g. ../shared/scenes/meshes/bunny.obj)
    SceneOverrides overrides;  // --width, --height: the smaller of the two sizes
    int repeat = 5;            // best of N for each timing
    // Eclair rows, each with these gpu::kCoherence* bits (GpuRenderOptions::coherence); empty:
    // one row with the renderer's default.
    std::vector<std::uint32_t> coherence;
    // More Eclair rows, each with these BVH builder settings "TRAV:INT:LEAF" (BvhSettings'
    // traversalCost, intersectionCost, maxLeafSize): the SAH tuned to the kernel.
    std::vector<std::string> bvh;
    // Eclair rows with tiles' image pass split in two (GpuRenderOptions::cameraHitsFirst):
    // "always", "sparse" (CameraHitSplit::WhereSparse) or "never".
    std::vector<std::string> cameraHitsFirst;
    int sampleStride = 7;      // Embree checked against the CPU reference on every Nth pixel
    std::string device;
    unsigned threads = 2;      // Embree's threads and the CPU reference's
};

int runEmbreeBench(const EmbreeBenchOptions& options);

}  // namespace eclair
