// recorded_ray_tree.h — the ray tree the shader recorded for one pixel sample
// (GpuRenderOptions::recordTree, kSpecRecordTree), read back and rebuilt as a RayNode tree for
// `eclair explain` to set beside the CPU reference's.
#pragma once

#include "gpu_types.h"
#include "scene/ray_tree.h"
#include "scene/scene.h"
#include "vulkan/gpu_commands.h"
#include "vulkan/gpu_frame.h"

namespace eclair {

// The tree of `log` (records in the shader's walk order, matched to their parents by signature
// path): kinds (a mirror child of a node with kt > 0 and no refracted factor is a TIR mirror),
// depth, weight, rays (positions plus `origin`, the scene's cameraRelativeOrigin), what each hit
// in `scene`'s lists, distance, ambient, local, kt, the child factors and each light's terms
// (LightTerm, area lights' means over their samples; no occluders). Throws UnsupportedError when
// the tree has more nodes than gpu::kRayTreeCapacity or more light terms than
// gpu::kRayTreeLightCapacity; ensure() fails for a record whose parent is missing.
RayNode recordedRayTree(const gpu::RayTreeLog& log, const Scene& scene, const Vec3& origin);

// Copies the frame's recorded tree back from the device.
gpu::RayTreeLog readRecordedTree(CommandRunner& runner, const GpuFrame& frame);

}  // namespace eclair
