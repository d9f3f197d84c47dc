// scene_buffers.glsl — the shader's view of the scene: buffers, push constants and the
// specialization constants that carry the scene's feature set (see gpu_types.h).
#ifndef ECLAIR_SCENE_BUFFERS_GLSL
#define ECLAIR_SCENE_BUFFERS_GLSL

#include "gpu_types.h"

layout(constant_id = kSpecShadows) const bool kShadows = true;
layout(constant_id = kSpecTransparentShadows) const bool kTransparentShadows = true;
layout(constant_id = kSpecReflection) const bool kReflection = true;
layout(constant_id = kSpecRefraction) const bool kRefraction = true;
layout(constant_id = kSpecPointLights) const bool kPointLights = true;
layout(constant_id = kSpecAreaLights) const bool kAreaLights = true;
layout(constant_id = kSpecLightAttenuation) const bool kLightAttenuation = true;
layout(constant_id = kSpecRayAttenuation) const bool kRayAttenuation = true;
layout(constant_id = kSpecFresnel) const bool kFresnel = true;
layout(constant_id = kSpecSpecular) const bool kSpecular = true;
layout(constant_id = kSpecStackSize) const uint kStackSize = 8u;
layout(constant_id = kSpecSpheres) const bool kSpheres = true;
layout(constant_id = kSpecTriangles) const bool kTriangles = true;
layout(constant_id = kSpecCones) const bool kCones = true;
layout(constant_id = kSpecSmoothNormals) const bool kSmoothNormals = true;
layout(constant_id = kSpecSubgroupCounters) const bool kSubgroupCounters = false;
layout(constant_id = kSpecSampling) const bool kSampling = false;
layout(constant_id = kSpecPass) const uint kPass = kPassImage;
layout(constant_id = kSpecLoopGuard) const bool kLoopGuard = false;
layout(constant_id = kSpecNaive) const uint kNaive = 0u;
layout(constant_id = kSpecCountNodes) const bool kCountNodes = false;
layout(constant_id = kSpecProbe) const bool kProbe = false;
layout(constant_id = kSpecLayer) const uint kLayer = kLayerImage;
layout(constant_id = kSpecRecordTree) const bool kRecordTree = false;
layout(constant_id = kSpecRecordPixel) const uint kRecordPixel = 0u;
layout(constant_id = kSpecRecordSample) const uint kRecordSample = 0u;
layout(constant_id = kSpecCoherence) const uint kCoherence = 0u;
const bool kPacketTraversal = (kCoherence & kCoherencePacket) != 0u;
const bool kMortonPixels = (kCoherence & kCoherenceMorton) != 0u;
const bool kShadowLeafBatches = (kCoherence & kCoherenceShadowLeafBatches) != 0u;
const bool kClosestLeafBatches = (kCoherence & kCoherenceClosestLeafBatches) != 0u;
const bool kSpeculativeLeaves = (kCoherence & kCoherenceSpeculativeLeaves) != 0u;
const bool kClosestLeavesQueued = (kCoherence & kCoherenceClosestLeavesQueued) != 0u;
const bool kShadowLeavesQueued = (kCoherence & kCoherenceShadowLeavesQueued) != 0u;
layout(constant_id = kSpecOccluderCache) const bool kOccluderCacheOn = true;
layout(constant_id = kSpecRecordTexels) const bool kRecordTexels = false;
layout(constant_id = kSpecPlanes) const bool kPlanes = true;
layout(constant_id = kSpecSampleLanes) const uint kSampleLanes = 1u;

layout(std430, binding = kBindingFrame) readonly buffer FrameBlock { FrameUniforms frameRecord; };
// The frame's uniforms, loaded once at the top of main (loadFrame) where no lane is masked yet:
// lavapipe loads a storage buffer lane by lane inside control flow, once for all lanes outside it.
FrameUniforms frame;
void loadFrame() { frame = frameRecord; }
layout(std430, binding = kBindingMaterials) readonly buffer MaterialBlock { Material materials[]; };
layout(std430, binding = kBindingPlanes) readonly buffer PlaneBlock { Plane planes[]; };
layout(std430, binding = kBindingPointLights) readonly buffer PointLightBlock { PointLight pointLights[]; };
layout(std430, binding = kBindingAreaLights) readonly buffer AreaLightBlock { AreaLight areaLights[]; };
layout(std430, binding = kBindingImage) buffer ImageBlock { vec4 radiance[]; };
layout(std430, binding = kBindingCounters) buffer CounterBlock { RayCounters counters; };
layout(std430, binding = kBindingPixelSamples) buffer PixelSampleBlock { PixelSamples pixelSamples[]; };
layout(std430, binding = kBindingPixelLevels) buffer PixelLevelBlock { uint pixelLevels[]; };
layout(std430, binding = kBindingWorkLists) buffer WorkListBlock { uint workLists[]; };
layout(std430, binding = kBindingAdaptive) buffer AdaptiveBlock { AdaptiveControl adaptive; };
layout(std430, binding = kBindingProbes) writeonly buffer ProbeBlock { PixelProbe probes[]; };
layout(std430, binding = kBindingProbes) writeonly buffer RayTreeBlock { RayTreeLog rayTree; };  // kRecordTree

layout(std430, binding = kBindingCameraHits) buffer CameraHitBlock {
    CameraHitHead hitHead;
    CameraHit cameraHits[];
};

layout(push_constant) uniform TileBlock { TilePush tile; };

// workLists holds, one after another, work list 0 and 1 (a pixel each item, y << 16 | x), each
// room for every pixel.
uint workListSlot(uint list, uint item) { return list * frame.width * frame.height + item; }
// This workgroup's place in a dispatch over a list (overList: x by y groups).
uint listGroup() { return gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x; }
// A dispatch of `groups` workgroups over a list, as x by y (x at most 65,535); listGroup() counts them.
uvec2 overList(uint groups) { return uvec2(min(groups, 65535u), groups == 0u ? 1u : (groups + 65534u) / 65535u); }

// The record arrays that may exceed one binding (host/vulkan/record_layout.h), read through
// primitiveAt, vertexNormalsAt, bvhNodeAt and primitiveIdAt. Built with ECLAIR_RECORD_CHUNKS
// (the chunked variant of whitted.comp), each array is split into chunks of
// 2^frame.recordChunkShift records, each chunk a buffer of its own reached through its device
// address, and the array's binding holds those addresses; otherwise the binding holds the records.
#ifdef ECLAIR_RECORD_CHUNKS
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer PrimitiveChunk { Primitive records[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer VertexNormalChunk { VertexNormals records[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer BvhNodeChunk { BvhNode records[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer PrimitiveIdChunk { uint records[]; };
layout(std430, binding = kBindingPrimitives) readonly buffer PrimitiveChunks { uvec2 primitiveChunks[]; };
layout(std430, binding = kBindingVertexNormals) readonly buffer VertexNormalChunks { uvec2 vertexNormalChunks[]; };
layout(std430, binding = kBindingBvhNodes) readonly buffer BvhNodeChunks { uvec2 bvhNodeChunks[]; };
layout(std430, binding = kBindingPrimitiveIds) readonly buffer PrimitiveIdChunks { uvec2 primitiveIdChunks[]; };
uint chunkOf(uint i) { return i >> frame.recordChunkShift; }
uint slotOf(uint i) { return i & ((1u << frame.recordChunkShift) - 1u); }
Primitive primitiveAt(uint i) { return PrimitiveChunk(primitiveChunks[chunkOf(i)]).records[slotOf(i)]; }
VertexNormals vertexNormalsAt(uint i) { return VertexNormalChunk(vertexNormalChunks[chunkOf(i)]).records[slotOf(i)]; }
BvhNode bvhNodeAt(uint i) { return BvhNodeChunk(bvhNodeChunks[chunkOf(i)]).records[slotOf(i)]; }
uint primitiveIdAt(uint i) { return PrimitiveIdChunk(primitiveIdChunks[chunkOf(i)]).records[slotOf(i)]; }
Material materialAt(uint i) { return materials[i]; }
PointLight pointLightAt(uint i) { return pointLights[i]; }
Plane planeAt(uint i) { return planes[i]; }
#else
layout(std430, binding = kBindingPrimitives) readonly buffer PrimitiveBlock { Primitive primitives[]; };
layout(std430, binding = kBindingVertexNormals) readonly buffer NormalBlock { VertexNormals vertexNormals[]; };
layout(std430, binding = kBindingBvhNodes) readonly buffer BvhBlock { BvhNode bvhNodes[]; };
layout(std430, binding = kBindingPrimitiveIds) readonly buffer PrimitiveIdBlock { uint primitiveIds[]; };
// The texel bindings are storage texel buffers: lavapipe inlines imageLoad, where texelFetch from
// a uniform texel buffer was a call per texel, the caller spilling its vector registers around
// it (3.5-4 % of the bunny's and rings' kernel instructions).
layout(binding = kBindingBvhNodeTexels, rgba32ui) uniform readonly restrict uimageBuffer bvhNodeTexels;
layout(binding = kBindingPrimitiveTexels, rgba32ui) uniform readonly restrict uimageBuffer primitiveTexels;
// With kRecordTexels every index fits the buffer views (recordTexelsFor checks the counts on the host).
Primitive primitiveAt(uint i) {
    if (!kRecordTexels) return primitives[i];
    const int first = int(i * kTexelsPerPrimitive);
    uvec4 a = imageLoad(primitiveTexels, first), b = imageLoad(primitiveTexels, first + 1);
    uvec4 c = imageLoad(primitiveTexels, first + 2);
    return Primitive(uintBitsToFloat(a.xyz), a.w, uintBitsToFloat(b), uintBitsToFloat(c));
}
VertexNormals vertexNormalsAt(uint i) { return vertexNormals[i]; }
layout(binding = kBindingMaterialTexels, rgba32ui) uniform readonly restrict uimageBuffer materialTexels;
layout(binding = kBindingPointLightTexels, rgba32ui) uniform readonly restrict uimageBuffer pointLightTexels;
layout(binding = kBindingPlaneTexels, rgba32ui) uniform readonly restrict uimageBuffer planeTexels;
PointLight pointLightAt(uint i) {
    if (!kRecordTexels) return pointLights[i];
    const int first = int(i * kTexelsPerPointLight);
    vec4 a = uintBitsToFloat(imageLoad(pointLightTexels, first)), b = uintBitsToFloat(imageLoad(pointLightTexels, first + 1));
    vec4 c = uintBitsToFloat(imageLoad(pointLightTexels, first + 2));
    return PointLight(a.xyz, a.w, b.xyz, b.w, c.xyz, c.w);
}
Plane planeAt(uint i) {
    if (!kRecordTexels) return planes[i];
    const int first = int(i * kTexelsPerPlane);
    uvec4 a = imageLoad(planeTexels, first), b = imageLoad(planeTexels, first + 1);
    return Plane(uintBitsToFloat(a.xyz), a.w, uintBitsToFloat(b.xyz), uintBitsToFloat(b.w));
}
Material materialAt(uint i) {
    if (!kRecordTexels) return materials[i];
    const int first = int(i * kTexelsPerMaterial);
    uvec4 a = imageLoad(materialTexels, first), b = imageLoad(materialTexels, first + 1);
    vec4 c = uintBitsToFloat(imageLoad(materialTexels, first + 2));
    uvec4 d = imageLoad(materialTexels, first + 3);
    return Material(uintBitsToFloat(a.xyz), uintBitsToFloat(a.w), uintBitsToFloat(b.xyz), uintBitsToFloat(b.w),
                    c.x, c.y, c.z, c.w, uintBitsToFloat(d.x), uintBitsToFloat(d.y), d.z, d.w);
}
BvhNode bvhNodeAt(uint i) {
    if (!kRecordTexels) return bvhNodes[i];
    const int first = int(i * kTexelsPerBvhNode);
    uvec4 a = imageLoad(bvhNodeTexels, first), b = imageLoad(bvhNodeTexels, first + 1);
    uvec4 c = imageLoad(bvhNodeTexels, first + 2), d = imageLoad(bvhNodeTexels, first + 3);
    return BvhNode(uintBitsToFloat(a.xyz), a.w, uintBitsToFloat(b.xyz), b.w, uintBitsToFloat(c.xyz), c.w,
                   uintBitsToFloat(d.xyz), d.w);
}
uint primitiveIdAt(uint i) { return primitiveIds[i]; }
#endif

#endif
