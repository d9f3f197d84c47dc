// embree_tracer.h — Intel Embree 3 beside Eclair (`eclair-lab bench-embree`): a triangle scene
// in Embree's own BVH, camera rays through every pixel centre and shadow rays from their hits to
// the point lights, on N threads of our own, one ray at a time (rtcIntersect1 / rtcOccluded1) or
// in packets of 4x2 pixels (rtcIntersect8 / rtcOccluded8). Built only where CMake found Embree 3.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scene/camera_basis.h"
#include "scene/scene.h"

namespace eclair {

enum class EmbreeRayMode { Single, Packet8 };

// "rtcIntersect1" / "rtcIntersect8 (4x2 pixels)".
std::string embreeModeName(EmbreeRayMode mode);

// Each pixel centre's camera-ray hit, row-major: t < 0 for a miss.
struct EmbreeCameraHits {
    int width = 0, height = 0;
    std::vector<float> t;
    std::vector<std::uint32_t> triangle;  // index into Scene::triangles
    std::vector<glm::vec3> normal;        // unit geometric normal, facing the camera
};

class EmbreeTracer {
public:
    // Triangles only (SceneError for any other primitive): the bench compares triangle meshes.
    EmbreeTracer(const Scene& scene, unsigned threads);
    ~EmbreeTracer();
    EmbreeTracer(const EmbreeTracer&) = delete;
    EmbreeTracer& operator=(const EmbreeTracer&) = delete;

    // "Embree 3.13.5 (ISA AVX2)".
    std::string version() const;
    unsigned threads() const { return threads_; }

    // The camera ray through every pixel centre of `camera` from `eye` (float, as the shader
    // builds it: normalize(w + sx u' + sy v')).
    EmbreeCameraHits traceCamera(const CameraBasis& camera, const Vec3& eye, EmbreeRayMode mode) const;

    // A shadow ray from every hit to every light on its front side (as the shading traces them),
    // starting `offset` above the surface. Returns per pixel bit i set when light i is blocked,
    // and the number of rays traced in `rays`.
    std::vector<std::uint32_t> traceShadows(const EmbreeCameraHits& hits, const CameraBasis& camera, const Vec3& eye,
                                            const std::vector<Vec3>& lights, float offset, EmbreeRayMode mode,
                                            std::uint64_t& rays) const;

private:
    struct Handles;
    std::unique_ptr<Handles> handles_;
    unsigned threads_;
};

}  // namespace eclair
