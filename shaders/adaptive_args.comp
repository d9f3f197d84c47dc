#version 450
// adaptive_args.comp — one invocation: turns the count of the work list just built into the
// indirect dispatches over it (64 invocations per workgroup, one an item, or for the refinement
// 1, 2, 4, ... an item, one dispatch for each lane count up to kSampleLanes; split over y beyond
// 65,535 groups), records the count for the statistics, and empties the other list for the next
// detection pass.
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
    adaptive.listCount[1u - built] = 0u;
}
