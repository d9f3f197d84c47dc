#version 450
// camera_hit_args.comp — one invocation between the two halves of a split image pass
// (kPassCameraHits, kPassShadeHits): turns the count of camera hits just listed into the indirect
// dispatch over them (64 per workgroup, split over y beyond 65,535 groups), hands the count to the
// shading pass as `listed` and empties the list for the next sample's camera pass.
#extension GL_GOOGLE_include_directive : require

#include "scene_buffers.glsl"

layout(local_size_x = 1, local_size_y = 1, local_size_z = 1) in;

void main() {
    loadFrame();
    uint count = hitHead.count;
    uvec2 groups = overList((count + kListGroupSize - 1u) / kListGroupSize);
    hitHead.dispatchX = groups.x;
    hitHead.dispatchY = groups.y;
    hitHead.dispatchZ = 1u;
    hitHead.listed = count;
    hitHead.count = 0u;
}
