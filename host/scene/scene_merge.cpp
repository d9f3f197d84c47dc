#include "scene/scene_merge.h"

#include <algorithm>
#include <utility>

#include <glm/geometric.hpp>

#include "scene/errors.h"

namespace eclair {

void mergeScene(Scene& target, const Scene& part, const MergeOptions& o, const std::string& where) {
    // Checked before anything is copied: includes that repeat each other multiply primitives.
    if (const std::size_t total = primitiveCount(target) + primitiveCount(part); total > o.maxPrimitives) {
        throw SceneError(where + ": the scene would hold " + std::to_string(total) + " primitives, more than the limit of " +
                         std::to_string(o.maxPrimitives));
    }
    const Transform& t = o.transform;
    const std::uint32_t materialBase = static_cast<std::uint32_t>(target.materials.size());
    auto material = [&](std::uint32_t m) { return o.material ? *o.material : materialBase + m; };
    if (!o.material) target.materials.insert(target.materials.end(), part.materials.begin(), part.materials.end());

    const double scale = t.uniformScale();
    if ((!part.spheres.empty() || !part.cones.empty()) && scale == 0.0) {
        throw SceneError(where + ": transform: a non-uniform scale cannot place spheres or cones");
    }
    const bool mirrored = t.determinant() < 0.0;  // keep the winding normal on the outside
    for (Sphere s : part.spheres) {
        s.center = t.point(s.center);
        s.radius *= scale;
        s.material = material(s.material);
        target.spheres.push_back(s);
    }
    for (Cone c : part.cones) {
        c.base = t.point(c.base);
        c.apex = t.point(c.apex);
        c.baseRadius *= scale;
        c.apexRadius *= scale;
        c.material = material(c.material);
        target.cones.push_back(c);
    }
    // Grown geometrically: an exact reserve on each of N merged meshes would copy every earlier
    // triangle again each time (quadratic in N).
    if (const std::size_t need = target.triangles.size() + part.triangles.size(); need > target.triangles.capacity()) {
        target.triangles.reserve(std::max(need, 2 * target.triangles.capacity()));
    }
    for (Triangle tri : part.triangles) {
        for (Vec3& v : tri.vertex) v = t.point(v);
        for (Vec3& n : tri.normal) n = t.normal(n);
        if (mirrored) {
            std::swap(tri.vertex[1], tri.vertex[2]);
            std::swap(tri.normal[1], tri.normal[2]);
        }
        tri.material = material(tri.material);
        target.triangles.push_back(tri);
    }
    for (Plane p : part.planes) {
        p.point = t.point(p.point);
        p.normal = t.normal(p.normal);
        p.material = material(p.material);
        target.planes.push_back(p);
    }
    if (o.lights) {
        for (PointLight l : part.pointLights) {
            l.position = t.point(l.position);
            target.pointLights.push_back(l);
        }
        for (AreaLight l : part.areaLights) {
            l.corner = t.point(l.corner);
            l.edgeU = t.vector(l.edgeU);
            l.edgeV = t.vector(l.edgeV);
            target.areaLights.push_back(l);
        }
    }
}

}  // namespace eclair
