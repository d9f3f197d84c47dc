// bounded_primitives.h — the scene's bounded primitives (spheres, triangles, cones) as one list,
// the input of the BVH both backends build. Planes are unbounded and stay outside.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/aabb.h"
#include "scene/scene.h"

namespace eclair {

enum class PrimitiveKind : std::uint8_t { Sphere, Triangle, Cone };

struct PrimitiveRef {
    PrimitiveKind kind;
    std::uint32_t index;  // into scene.spheres, scene.triangles or scene.cones
};

// Spheres, then triangles, then cones, in scene order.
std::vector<PrimitiveRef> boundedPrimitives(const Scene& scene);

Aabb boundsOf(const Scene& scene, PrimitiveRef ref);

std::vector<Aabb> boundsOf(const Scene& scene, const std::vector<PrimitiveRef>& refs);

}  // namespace eclair
