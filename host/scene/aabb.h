// aabb.h — an axis-aligned bounding box in double precision.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include "scene/scene.h"

namespace eclair {

struct Aabb {
    Vec3 min{std::numeric_limits<double>::infinity()};
    Vec3 max{-std::numeric_limits<double>::infinity()};

    bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    void grow(const Vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void grow(const Aabb& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    Vec3 extent() const { return empty() ? Vec3(0.0) : max - min; }
    Vec3 centre() const { return 0.5 * (min + max); }
    // Surface area; 0 for an empty box.
    double area() const {
        Vec3 e = extent();
        return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
    }
    bool contains(const Aabb& b) const {
        return b.empty() || (glm::all(glm::lessThanEqual(min, b.min)) &&
                             glm::all(glm::greaterThanEqual(max, b.max)));
    }
};

inline Aabb boundsOf(const Sphere& s) {
    return {s.center - Vec3(s.radius), s.center + Vec3(s.radius)};
}

inline Aabb boundsOf(const Triangle& t) {
    Aabb b;
    for (const Vec3& v : t.vertex) b.grow(v);
    return b;
}

// The union of the boxes of the two end discs: a disc of radius r around unit axis a reaches
// r sqrt(1 - a_i^2) along axis i.
inline Aabb boundsOf(const Cone& c) {
    Vec3 axis = c.apex - c.base;
    axis /= std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    Vec3 reach{std::sqrt(std::max(0.0, 1.0 - axis.x * axis.x)),
               std::sqrt(std::max(0.0, 1.0 - axis.y * axis.y)),
               std::sqrt(std::max(0.0, 1.0 - axis.z * axis.z))};
    Aabb b;
    b.grow(Aabb{c.base - c.baseRadius * reach, c.base + c.baseRadius * reach});
    b.grow(Aabb{c.apex - c.apexRadius * reach, c.apex + c.apexRadius * reach});
    return b;
}

}  // namespace eclair
