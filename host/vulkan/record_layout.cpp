#include "vulkan/record_layout.h"

#include <algorithm>
#include <bit>

#include "scene/bvh_builder.h"

namespace eclair {
namespace {

template <typename Record>
RecordArray arrayOf(gpu::uint binding, const char* name, std::uint64_t count, bool chunkable) {
    return {.binding = binding, .name = name, .count = count, .recordBytes = sizeof(Record), .chunkable = chunkable};
}

template <typename Record>
RecordArray arrayOf(gpu::uint binding, const char* name, const std::vector<Record>& records, bool chunkable) {
    RecordArray a = arrayOf<Record>(binding, name, records.size(), chunkable);
    a.records = records.data();
    return a;
}

}  // namespace

std::vector<RecordArray> recordArraysOf(const Scene& scene, bool probe) {
    const std::uint64_t bounded = scene.spheres.size() + scene.triangles.size() + scene.cones.size();
    const bool smooth = std::any_of(scene.triangles.begin(), scene.triangles.end(),
                                    [](const Triangle& t) { return t.smooth; });
    const std::uint64_t leafSize = BvhSettings{}.maxLeafSize, leaves = (bounded + leafSize - 1) / leafSize;
    RecordArray nodes = arrayOf<gpu::BvhNode>(gpu::kBindingBvhNodes, "BVH nodes",
                                              bounded == 0 ? 0 : std::max<std::uint64_t>(1, leaves - 1), true);
    nodes.atLeast = true;
    return {arrayOf<gpu::Material>(gpu::kBindingMaterials, "materials", scene.materials.size(), false),
            arrayOf<gpu::Primitive>(gpu::kBindingPrimitives, "primitives", bounded, true),
            arrayOf<gpu::Plane>(gpu::kBindingPlanes, "planes", scene.planes.size(), false),
            arrayOf<gpu::PointLight>(gpu::kBindingPointLights, "point lights", scene.pointLights.size(), false),
            arrayOf<gpu::AreaLight>(gpu::kBindingAreaLights, "area lights", scene.areaLights.size(), false),
            nodes,
            arrayOf<gpu::VertexNormals>(gpu::kBindingVertexNormals, "vertex normals", smooth ? bounded : 0, true),
            arrayOf<gpu::uint>(gpu::kBindingPrimitiveIds, "primitive ids", probe ? bounded : 0, true)};
}

std::vector<RecordArray> recordArraysAtMost(const Scene& scene, bool probe, std::uint32_t maxConePieces) {
    const std::uint64_t references =
        scene.spheres.size() + scene.triangles.size() + scene.cones.size() * std::uint64_t(std::max(1u, maxConePieces));
    std::vector<RecordArray> arrays = recordArraysOf(scene, probe);
    for (RecordArray& a : arrays) {
        a.atLeast = false;
        if (a.binding == gpu::kBindingPrimitives) a.count = references;
        if (a.binding == gpu::kBindingBvhNodes) a.count = references == 0 ? 0 : std::max<std::uint64_t>(1, references - 1);
        if ((a.binding == gpu::kBindingVertexNormals || a.binding == gpu::kBindingPrimitiveIds) && a.count != 0) a.count = references;
    }
    return arrays;
}

std::vector<RecordArray> recordArraysOf(const GpuSceneData& data, bool probe) {
    static const std::vector<gpu::uint> none;
    return {arrayOf(gpu::kBindingMaterials, "materials", data.materials, false),
            arrayOf(gpu::kBindingPrimitives, "primitives", data.primitives, true),
            arrayOf(gpu::kBindingPlanes, "planes", data.planes, false),
            arrayOf(gpu::kBindingPointLights, "point lights", data.pointLights, false),
            arrayOf(gpu::kBindingAreaLights, "area lights", data.areaLights, false),
            arrayOf(gpu::kBindingBvhNodes, "BVH nodes", data.bvhNodes, true),
            arrayOf(gpu::kBindingVertexNormals, "vertex normals", data.vertexNormals, true),
            arrayOf(gpu::kBindingPrimitiveIds, "primitive ids", probe ? data.primitiveIds : none, true)};
}

std::uint64_t RecordLayout::chunksOf(const RecordArray& a) const {
    if (!chunked || !a.chunkable) return 1;
    const std::uint64_t records = a.count == 0 ? 1 : a.count;
    return (records + (std::uint64_t(1) << chunkShift) - 1) >> chunkShift;
}

std::uint64_t RecordLayout::chunkRecords(const RecordArray& a, std::uint64_t chunk) const {
    const std::uint64_t records = a.count == 0 ? 1 : a.count;
    if (!chunked || !a.chunkable) return records;
    const std::uint64_t first = chunk << chunkShift;
    return std::min(records - first, std::uint64_t(1) << chunkShift);
}

RecordLayout layoutRecords(const std::vector<RecordArray>& arrays, const BufferLimits& limits) {
    const std::uint64_t bound = std::min(limits.bindingRange, limits.chunkBytes);
    std::uint64_t largestRecord = 0;
    bool beyond = false;
    for (const RecordArray& a : arrays) {
        if (!a.chunkable) continue;
        largestRecord = std::max(largestRecord, a.recordBytes);
        beyond = beyond || a.bytes() > bound;
    }
    if (!beyond || !limits.deviceAddresses) return {};
    // 2^shift records of the largest kind fit one chunk; a shift of 31 keeps indices in 32 bits.
    const std::uint64_t perChunk = std::max<std::uint64_t>(1, limits.chunkBytes / largestRecord);
    return {.chunked = true, .chunkShift = std::min(31u, static_cast<std::uint32_t>(std::bit_width(perChunk) - 1))};
}

}  // namespace eclair
