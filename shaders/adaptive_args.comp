#version 450
// adaptive_args.comp — one invocation: turns the count of the work list just built into the
// indirect dispatch over it (64 items per workgroup, split over y beyond 65,535 groups), records
// the count for the statistics, and empties the other list for the next detection pass; at level
// 1 also the dispatch over the dense blocks (a workgroup each).
#extension GL_GOOGLE_include_directive : require

#include "scene_buffers.glsl"

layout(local_size_x = 1, local_size_y = 1, local_size_z = 1) in;

void main() {
    uint built = tile.listIn;  // here: the list just built
    uint count = adaptive.listCount[built];
    uint groups = (count + kListGroupSize - 1u) / kListGroupSize;
    adaptive.dispatchX = min(groups, 65535u);
    adaptive.dispatchY = groups == 0u ? 1u : (groups + 65534u) / 65535u;
    adaptive.dispatchZ = 1u;
    if (tile.level >= 1u && tile.level <= 8u) adaptive.levelPixels[tile.level - 1u] = count;
    if (tile.level == 1u) {  // level 1's dense pass: a workgroup per dense block
        uint blocks = adaptive.denseBlocks;
        adaptive.denseDispatchX = min(blocks, 65535u);
        adaptive.denseDispatchY = blocks == 0u ? 1u : (blocks + 65534u) / 65535u;
        adaptive.denseDispatchZ = 1u;
    }
    adaptive.listCount[1u - built] = 0u;
}
