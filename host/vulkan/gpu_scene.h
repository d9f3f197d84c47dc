// gpu_scene.h — packs a Scene into the std430 records of shaders/gpu_types.h. Pure C++, no
// Vulkan: the packing is testable on any machine.
#pragma once

#include <array>
#include <vector>

#include "gpu_types.h"
#include "scene/bvh_builder.h"
#include "scene/scene.h"
#include "scene/scene_features.h"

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
// index does not fit the primitive tag.
GpuSceneData packScene(const Scene& scene);

// The float32 node of a host node, its boxes rounded outwards so they stay conservative.
gpu::BvhNode toGpuNode(const BvhNode& node);

// Specialization-constant values, indexed by the kSpec* ids. Throws UnsupportedError when the
// scene's max_depth needs a deeper pending-ray stack than the shader allows.
std::array<std::uint32_t, gpu::kSpecCount> specializationFor(const SceneFeatures& features,
                                                             int maxDepth);

}  // namespace eclair
