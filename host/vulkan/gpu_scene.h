// gpu_scene.h — packs a Scene into the std430 records of shaders/gpu_types.h. Pure C++, no
// Vulkan: the packing is testable on any machine.
#pragma once

#include <vector>

#include "gpu_types.h"
#include "scene/bvh_builder.h"
#include "scene/scene.h"

namespace eclair {

struct GpuSceneData {
    gpu::FrameUniforms frame{};
    std::vector<gpu::Material> materials;
    std::vector<gpu::Primitive> primitives;        // in BVH leaf order
    std::vector<gpu::VertexNormals> vertexNormals;  // like primitives; empty without smooth triangles
    std::vector<gpu::uint> primitiveIds;            // like primitives: gpu::surfaceId(kind, scene index)
    std::vector<gpu::BvhNode> bvhNodes;            // over the primitives
    BvhStats bvhStats;
    std::vector<gpu::Plane> planes;
    std::vector<gpu::PointLight> pointLights;
    std::vector<gpu::AreaLight> areaLights;
};

// Throws UnsupportedError when the BVH is deeper than the shader's traversal stack or a material
// index does not fit the primitive tag. cameraRelative (the default): the records hold the scene
// translated in double so that the camera sits at the origin (camera_relative.h), and the BVH is
// built over that; false (gpu::kNaiveWorldCoordinates): world coordinates, rounded as given.
// maxConePieces: the most BVH references a slanted cone is split into (scene/bvh_references.h);
// bvh: the builder's settings (bins, leaf size, SAH costs).
GpuSceneData packScene(const Scene& scene, bool cameraRelative = true, std::uint32_t maxConePieces = 8,
                       const BvhSettings& bvh = {});

// The scene in the coordinates packScene(scene, cameraRelative) rounds to float: what the
// records, the frame's eye and a probe's rays and points refer to.
Scene packedCoordinates(const Scene& scene, bool cameraRelative = true);

// Every field of the frame's uniforms: the pre-scaled camera, the scene's constants and counts,
// and the antialiasing samples per pixel (uniform: spp; adaptive: base_spp; none: 1), seed and
// threshold; recordChunkShift 0 (GpuFrame sets it from the record layout). packScene fills
// GpuSceneData::frame with it.
gpu::FrameUniforms frameUniformsFor(const Scene& scene, gpu::uint primitiveCount, gpu::uint bvhNodeCount);

// The float32 node of a host node, its boxes rounded outwards so they stay conservative.
gpu::BvhNode toGpuNode(const BvhNode& node);

}  // namespace eclair
