#version 450
// adaptive_args.comp — one invocation: turns the count of the work list just built into the
// indirect dispatches over it (64 invocations per workgroup, one an item, or for the refinement
// 1, 2, 4 or 8 an item, one dispatch for each lane count up to kSampleLanes; split over y beyond
// 65,535 groups), records the count for the statistics, and empties the other list for the next
// detection pass; at level 1 also the dense pass's dispatches (as many workgroups per dense
// block, or per block of the region's tiles, as a pixel takes lanes).
#extension GL_GOOGLE_include_directive : require

#include "scene_buffers.glsl"

layout(local_size_x = 1, local_size_y = 1, local_size_z = 1) in;

void main() {
    loadFrame();
    uint built = tile.listIn;  // here: the list just built
    uint count = adaptive.listCount[built];
    uvec2 list = overList((count + kListGroupSize - 1u) / kListGroupSize);
    adaptive.dispatchX = list.x;
    adaptive.dispatchY = list.y;
    adaptive.dispatchZ = 1u;
    // The refinement's lanes: 2^i per listed pixel, each tracing one of its samples.
    for (uint i = 0u; i < kLaneCounts; ++i) {
        uvec2 lanes = overList((count * min(1u << i, kSampleLanes) + kListGroupSize - 1u) / kListGroupSize);
        adaptive.refineDispatch[i] = DispatchCommand(lanes.x, lanes.y, 1u, 0u);
    }
    if (tile.level >= 1u && tile.level <= 8u) adaptive.levelPixels[tile.level - 1u] = count;
    if (tile.level == 1u) {
        // Level 1's dense pass: a workgroup per listed dense block, or, where half the region's
        // blocks or more are dense, the region as tiles (rows spread as a tile pass's are), the
        // blocks that are not dense returning at once.
        uint blocks = adaptive.denseBlocks;
        uvec2 region = (tile.extent + uvec2(kWorkgroupSize - 1u)) / kWorkgroupSize;
        bool byRegion = blocks != 0u && 2u * blocks >= region.x * region.y;
        // (n lanes a pixel: n times the workgroups along x, or for each block.)
        adaptive.denseByRegion = byRegion ? 1u : 0u;
        for (uint i = 0u; i < kLaneCounts; ++i) {
            uint n = min(1u << i, kSampleLanes);
            uvec2 dense = byRegion ? uvec2(region.x * n, region.y) : overList(blocks * n);
            adaptive.denseDispatch[i] = DispatchCommand(dense.x, dense.y, 1u, 0u);
        }
    }
    adaptive.listCount[1u - built] = 0u;
}
