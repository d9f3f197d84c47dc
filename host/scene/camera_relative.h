// camera_relative.h — large-world coordinates: the scene translated, in double, so that its
// camera sits at the origin. Both backends render this copy (the CPU reference before building
// its BVH, the Vulkan backend before rounding records to float), so float precision follows
// distance from the camera, and a scene and its translate give the same image.
#pragma once

#include "scene/scene.h"

namespace eclair {

// Every position of `scene` (camera, point and area lights, spheres, triangles, cones, planes)
// minus camera.from, in double; directions, radii and normals unchanged. Each plane's point
// becomes the plane's point nearest the camera (n times its signed distance), so a plane's
// record holds only that distance. A camera that is not finite (NaN, Inf) is left where it is,
// with the scene: its rays hit nothing either way.
Scene cameraRelative(const Scene& scene);

// Every position of `scene` plus `by`, in double (the same positions as cameraRelative moves).
Scene translatedScene(const Scene& scene, const Vec3& by);

// The translation cameraRelative subtracts: camera.from, or 0 for a camera that is not finite.
Vec3 cameraRelativeOrigin(const Scene& scene);

}  // namespace eclair
