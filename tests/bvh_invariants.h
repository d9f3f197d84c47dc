// bvh_invariants.h — what every built BVH must satisfy, as one check the BVH tests and the
// fuzz targets share.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "scene/bvh_builder.h"

namespace eclair::test {

// The first broken invariant of `bvh` built over `boxes` with leaves of at most `maxLeaf`
// primitives, or "" when it has none: every primitive appears once in the leaf order, every leaf
// slot is covered once and lies inside its box, children follow and nest in their parents.
std::string bvhProblem(const Bvh& bvh, std::span<const Aabb> boxes, std::uint32_t maxLeaf);

}  // namespace eclair::test
