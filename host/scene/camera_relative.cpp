#include "scene/camera_relative.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace eclair {

Vec3 cameraRelativeOrigin(const Scene& scene) {
    const Vec3& from = scene.camera.from;
    const bool finite = std::isfinite(from.x) && std::isfinite(from.y) && std::isfinite(from.z);
    return finite ? from : Vec3(0.0);
}

Scene translatedScene(const Scene& scene, const Vec3& by) {
    Scene s = scene;
    s.camera.from += by;
    s.camera.at += by;
    for (PointLight& l : s.pointLights) l.position += by;
    for (AreaLight& l : s.areaLights) l.corner += by;
    for (Sphere& sphere : s.spheres) sphere.center += by;
    for (Triangle& t : s.triangles) {
        for (Vec3& v : t.vertex) v += by;
    }
    for (Cone& c : s.cones) {
        c.base += by;
        c.apex += by;
    }
    for (Plane& p : s.planes) p.point += by;
    return s;
}

Scene cameraRelative(const Scene& scene) {
    Scene s = translatedScene(scene, -cameraRelativeOrigin(scene));
    for (Plane& p : s.planes) {
        const double lengthSquared = glm::dot(p.normal, p.normal);
        if (lengthSquared > 0.0) p.point = p.normal * (glm::dot(p.point, p.normal) / lengthSquared);
    }
    return s;
}

}  // namespace eclair
