#include "scene/bounded_primitives.h"

namespace eclair {

std::vector<PrimitiveRef> boundedPrimitives(const Scene& scene) {
    std::vector<PrimitiveRef> refs;
    refs.reserve(scene.spheres.size() + scene.triangles.size() + scene.cones.size());
    auto add = [&](PrimitiveKind kind, std::size_t count) {
        for (std::size_t i = 0; i < count; ++i) refs.push_back({kind, static_cast<std::uint32_t>(i)});
    };
    add(PrimitiveKind::Sphere, scene.spheres.size());
    add(PrimitiveKind::Triangle, scene.triangles.size());
    add(PrimitiveKind::Cone, scene.cones.size());
    return refs;
}

Aabb boundsOf(const Scene& scene, PrimitiveRef ref) {
    switch (ref.kind) {
    case PrimitiveKind::Sphere: return boundsOf(scene.spheres[ref.index]);
    case PrimitiveKind::Triangle: return boundsOf(scene.triangles[ref.index]);
    case PrimitiveKind::Cone: return boundsOf(scene.cones[ref.index]);
    }
    return {};
}

std::vector<Aabb> boundsOf(const Scene& scene, const std::vector<PrimitiveRef>& refs) {
    std::vector<Aabb> bounds;
    bounds.reserve(refs.size());
    for (PrimitiveRef ref : refs) bounds.push_back(boundsOf(scene, ref));
    return bounds;
}

}  // namespace eclair
