#include "lab/embree_tracer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

#include "scene/errors.h"

namespace eclair {

std::string embreeModeName(EmbreeRayMode mode) {
    return mode == EmbreeRayMode::Single ? "rtcIntersect1" : "rtcIntersect8 (4x2 pixels)";
}

struct EmbreeTracer::Handles {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    ~Handles() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

namespace {

// Embree reports failures through its device; the call that failed is named with the code.
void checkEmbree(RTCDevice device, const char* call) {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE) throw std::runtime_error(std::string(call) + " failed: Embree error " + std::to_string(int(e)));
}

// Pixel blocks of 4x2 (a packet of 8), handed out band by band (2 rows) to `threads` workers.
constexpr int kBlockWidth = 4, kBlockHeight = 2;

template <typename Body>
void forEachBand(int height, unsigned threads, Body&& body) {
    const int bands = (height + kBlockHeight - 1) / kBlockHeight;
    std::atomic<int> next{0};
    auto work = [&] {
        for (int b; (b = next.fetch_add(1)) < bands;) body(b * kBlockHeight);
    };
    std::vector<std::thread> workers;
    for (unsigned i = 1; i < threads; ++i) workers.emplace_back(work);
    work();
    for (std::thread& t : workers) t.join();
}

// The camera axes in float as the shader packs them: u * tanHalfFov * aspect, v * tanHalfFov, w.
struct FloatCamera {
    glm::vec3 eye, u, v, w;
    float width, height;
    FloatCamera(const CameraBasis& c, const Vec3& e)
        : eye(e), u(c.u * (c.tanHalfFov * c.aspect)), v(c.v * c.tanHalfFov), w(c.w), width(float(c.width)),
          height(float(c.height)) {}
    glm::vec3 direction(int x, int y) const {
        const float sx = 2.0f * (float(x) + 0.5f) / width - 1.0f;
        const float sy = 1.0f - 2.0f * (float(y) + 0.5f) / height;
        return glm::normalize(w + sx * u + sy * v);
    }
};

void storeHit(EmbreeCameraHits& out, std::size_t i, float tfar, unsigned geomID, unsigned primID, glm::vec3 ng,
              const glm::vec3& d) {
    if (geomID == RTC_INVALID_GEOMETRY_ID) return;
    out.t[i] = tfar;
    out.triangle[i] = primID;
    ng = glm::normalize(ng);
    out.normal[i] = glm::dot(ng, d) > 0.0f ? -ng : ng;
}

}  // namespace

EmbreeTracer::EmbreeTracer(const Scene& scene, unsigned threads)
    : handles_(std::make_unique<Handles>()), threads_(std::max(1u, threads)) {
    if (!scene.spheres.empty() || !scene.cones.empty() || !scene.planes.empty() || scene.triangles.empty()) {
        throw SceneError(scene.sourcePath + ": bench-embree compares triangle meshes only (the scene has " +
                         std::to_string(scene.spheres.size()) + " spheres, " + std::to_string(scene.cones.size()) +
                         " cones, " + std::to_string(scene.planes.size()) + " planes, " +
                         std::to_string(scene.triangles.size()) + " triangles)");
    }
    const std::string config = "threads=" + std::to_string(threads_);
    handles_->device = rtcNewDevice(config.c_str());
    if (!handles_->device) throw std::runtime_error("rtcNewDevice failed: Embree error " + std::to_string(int(rtcGetDeviceError(nullptr))));
    RTCDevice device = handles_->device;
    handles_->scene = rtcNewScene(device);
    checkEmbree(device, "rtcNewScene");
    RTCGeometry mesh = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    checkEmbree(device, "rtcNewGeometry");
    const std::size_t n = scene.triangles.size();
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
    checkEmbree(device, "rtcSetNewGeometryBuffer (vertices)");
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
    checkEmbree(device, "rtcSetNewGeometryBuffer (indices)");
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < 3; ++k) {
            for (int c = 0; c < 3; ++c) vertices[9 * i + 3 * k + std::size_t(c)] = float(scene.triangles[i].vertex[k][c]);
            indices[3 * i + k] = unsigned(3 * i + k);
        }
    }
    rtcCommitGeometry(mesh);
    checkEmbree(device, "rtcCommitGeometry");
    rtcAttachGeometry(handles_->scene, mesh);
    rtcReleaseGeometry(mesh);
    checkEmbree(device, "rtcAttachGeometry");
    rtcCommitScene(handles_->scene);
    checkEmbree(device, "rtcCommitScene");
}

EmbreeTracer::~EmbreeTracer() = default;

std::string EmbreeTracer::version() const {
    const auto v = rtcGetDeviceProperty(handles_->device, RTC_DEVICE_PROPERTY_VERSION);
    return "Embree " + std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100) +
           (rtcGetDeviceProperty(handles_->device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) ? " (native 8-wide packets)"
                                                                                             : " (8-wide packets emulated)");
}

EmbreeCameraHits EmbreeTracer::traceCamera(const CameraBasis& camera, const Vec3& eye, EmbreeRayMode mode) const {
    const FloatCamera cam(camera, eye);
    EmbreeCameraHits out;
    out.width = int(camera.width);
    out.height = int(camera.height);
    const std::size_t pixels = std::size_t(out.width) * std::size_t(out.height);
    out.t.assign(pixels, -1.0f);
    out.triangle.assign(pixels, 0u);
    out.normal.assign(pixels, glm::vec3(0.0f));
    RTCScene scene = handles_->scene;
    const float inf = std::numeric_limits<float>::infinity();
    forEachBand(out.height, threads_, [&](int y0) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        for (int x0 = 0; x0 < out.width; x0 += kBlockWidth) {
            if (mode == EmbreeRayMode::Single) {
                for (int y = y0; y < std::min(y0 + kBlockHeight, out.height); ++y) {
                    for (int x = x0; x < std::min(x0 + kBlockWidth, out.width); ++x) {
                        const glm::vec3 d = cam.direction(x, y);
                        RTCRayHit r{};
                        r.ray = {cam.eye.x, cam.eye.y, cam.eye.z, 0.0f, d.x, d.y, d.z, 0.0f, inf, ~0u, 0u, 0u};
                        r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                        rtcIntersect1(scene, &context, &r);
                        storeHit(out, std::size_t(y) * std::size_t(out.width) + std::size_t(x), r.ray.tfar, r.hit.geomID,
                                 r.hit.primID, {r.hit.Ng_x, r.hit.Ng_y, r.hit.Ng_z}, d);
                    }
                }
                continue;
            }
            alignas(32) int valid[8];
            alignas(32) RTCRayHit8 r;
            glm::vec3 d[8];
            for (int k = 0; k < 8; ++k) {
                const int x = x0 + k % kBlockWidth, y = y0 + k / kBlockWidth;
                valid[k] = x < out.width && y < out.height ? -1 : 0;
                d[k] = cam.direction(std::min(x, out.width - 1), std::min(y, out.height - 1));
                r.ray.org_x[k] = cam.eye.x;
                r.ray.org_y[k] = cam.eye.y;
                r.ray.org_z[k] = cam.eye.z;
                r.ray.dir_x[k] = d[k].x;
                r.ray.dir_y[k] = d[k].y;
                r.ray.dir_z[k] = d[k].z;
                r.ray.tnear[k] = 0.0f;
                r.ray.tfar[k] = inf;
                r.ray.time[k] = 0.0f;
                r.ray.mask[k] = ~0u;
                r.ray.id[k] = unsigned(k);
                r.ray.flags[k] = 0u;
                r.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
            }
            rtcIntersect8(valid, scene, &context, &r);
            for (int k = 0; k < 8; ++k) {
                if (!valid[k]) continue;
                const int x = x0 + k % kBlockWidth, y = y0 + k / kBlockWidth;
                storeHit(out, std::size_t(y) * std::size_t(out.width) + std::size_t(x), r.ray.tfar[k], r.hit.geomID[k],
                         r.hit.primID[k], {r.hit.Ng_x[k], r.hit.Ng_y[k], r.hit.Ng_z[k]}, d[k]);
            }
        }
    });
    return out;
}

std::vector<std::uint32_t> EmbreeTracer::traceShadows(const EmbreeCameraHits& hits, const CameraBasis& camera,
                                                      const Vec3& eye, const std::vector<Vec3>& lights, float offset,
                                                      EmbreeRayMode mode, std::uint64_t& rays) const {
    const FloatCamera cam(camera, eye);
    std::vector<std::uint32_t> blocked(hits.t.size(), 0u);
    std::atomic<std::uint64_t> traced{0};
    RTCScene scene = handles_->scene;
    // The shadow ray of pixel i to light l, or false when the light is behind the surface.
    auto shadowRay = [&](int x, int y, std::size_t l, glm::vec3& origin, glm::vec3& direction, float& length) {
        const std::size_t i = std::size_t(y) * std::size_t(hits.width) + std::size_t(x);
        if (hits.t[i] < 0.0f) return false;
        const glm::vec3 n = hits.normal[i];
        const glm::vec3 p = cam.eye + hits.t[i] * cam.direction(x, y);
        const glm::vec3 toLight = glm::vec3(lights[l]) - p;
        length = glm::length(toLight);
        direction = toLight / length;
        if (!(glm::dot(n, direction) > 0.0f)) return false;
        origin = p + offset * n;
        length = glm::length(glm::vec3(lights[l]) - origin);
        return true;
    };
    forEachBand(hits.height, threads_, [&](int y0) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        std::uint64_t count = 0;
        for (int x0 = 0; x0 < hits.width; x0 += kBlockWidth) {
            for (std::size_t l = 0; l < lights.size(); ++l) {
                if (mode == EmbreeRayMode::Single) {
                    for (int y = y0; y < std::min(y0 + kBlockHeight, hits.height); ++y) {
                        for (int x = x0; x < std::min(x0 + kBlockWidth, hits.width); ++x) {
                            glm::vec3 o, d;
                            float length;
                            if (!shadowRay(x, y, l, o, d, length)) continue;
                            RTCRay r{o.x, o.y, o.z, 0.0f, d.x, d.y, d.z, 0.0f, length, ~0u, 0u, 0u};
                            rtcOccluded1(scene, &context, &r);
                            ++count;
                            if (r.tfar < 0.0f) blocked[std::size_t(y) * std::size_t(hits.width) + std::size_t(x)] |= 1u << l;
                        }
                    }
                    continue;
                }
                alignas(32) int valid[8];
                alignas(32) RTCRay8 r;
                for (int k = 0; k < 8; ++k) {
                    const int x = x0 + k % kBlockWidth, y = y0 + k / kBlockWidth;
                    glm::vec3 o(0.0f), d(0.0f, 0.0f, 1.0f);
                    float length = 0.0f;
                    valid[k] = x < hits.width && y < hits.height && shadowRay(x, y, l, o, d, length) ? -1 : 0;
                    count += valid[k] ? 1u : 0u;
                    r.org_x[k] = o.x;
                    r.org_y[k] = o.y;
                    r.org_z[k] = o.z;
                    r.dir_x[k] = d.x;
                    r.dir_y[k] = d.y;
                    r.dir_z[k] = d.z;
                    r.tnear[k] = 0.0f;
                    r.tfar[k] = length;
                    r.time[k] = 0.0f;
                    r.mask[k] = ~0u;
                    r.id[k] = unsigned(k);
                    r.flags[k] = 0u;
                }
                rtcOccluded8(valid, scene, &context, &r);
                for (int k = 0; k < 8; ++k) {
                    if (!valid[k] || r.tfar[k] >= 0.0f) continue;
                    const int x = x0 + k % kBlockWidth, y = y0 + k / kBlockWidth;
                    blocked[std::size_t(y) * std::size_t(hits.width) + std::size_t(x)] |= 1u << l;
                }
            }
        }
        traced += count;
    });
    rays = traced;
    return blocked;
}

}  // namespace eclair
