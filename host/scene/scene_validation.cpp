#include "scene/scene_validation.h"

#include <array>
#include <cmath>
#include <string_view>
#include <initializer_list>
#include <sstream>

#include <glm/geometric.hpp>

#include "bvh_layout.h"
#include "render_limits.h"
#include "scene/antialiasing.h"
#include "scene/errors.h"

namespace eclair {
namespace {

constexpr double kUnitLengthTolerance = 1e-6;
static_assert(kMaxScenePrimitives <= gpu::kBvhMaxFirst, "every scene the loader accepts has a BVH the shader addresses");

// " (got v)", v as printf's %g shows it (a stream's default format).
std::string got(double v) {
    std::ostringstream text;
    text << " (got " << v << ")";
    return text.str();
}

std::string formatted(double v) {
    std::ostringstream text;
    text << v;
    return text.str();
}

SceneProblem firstOf(std::initializer_list<SceneProblem> problems) {
    for (const SceneProblem& p : problems) {
        if (p) return p;
    }
    return {};
}

SceneProblem finite(std::string_view key, double v) {
    if (!std::isfinite(v)) return {std::string(key), "must be finite" + got(v)};
    return {};
}

SceneProblem positive(std::string_view key, double v) {
    if (SceneProblem p = finite(key, v)) return p;
    if (!(v > 0.0)) return {std::string(key), "must be > 0" + got(v)};
    return {};
}

SceneProblem nonNegative(std::string_view key, double v, double hi) {
    if (SceneProblem p = finite(key, v)) return p;
    if (!(v >= 0.0)) return {std::string(key), "must be >= 0" + got(v)};
    if (!(v <= hi)) return {std::string(key), "must be <= " + formatted(hi) + got(v)};
    return {};
}

SceneProblem inRange(std::string_view key, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
        std::ostringstream range;
        range << "must be in [" << lo << ", " << hi << "]";
        return {std::string(key), range.str() + got(v)};
    }
    return {};
}

SceneProblem inRange(std::string_view key, int v, int lo, int hi) {
    if (v < lo || v > hi) {
        return {std::string(key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " + std::to_string(v) + ")"};
    }
    return {};
}

// Finite, each component within +-kMaxCoordinate.
SceneProblem finiteVector(std::string_view key, const Vec3& v) {
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(v[i])) return {std::string(key), "element " + std::to_string(i) + " is not finite" + got(v[i])};
        if (!(std::abs(v[i]) <= kMaxCoordinate)) {
            return {std::string(key), "element " + std::to_string(i) + " must be in [-" + formatted(kMaxCoordinate) + ", " +
                             formatted(kMaxCoordinate) + "]" + got(v[i])};
        }
    }
    return {};
}

SceneProblem nonNegativeVector(std::string_view key, const Vec3& v, double hi) {
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(v[i])) return {std::string(key), "element " + std::to_string(i) + " is not finite" + got(v[i])};
        if (!(v[i] >= 0.0)) return {std::string(key), "element " + std::to_string(i) + " must be >= 0" + got(v[i])};
        if (!(v[i] <= hi)) return {std::string(key), "element " + std::to_string(i) + " must be <= " + formatted(hi) + got(v[i])};
    }
    return {};
}

// f(d) = 1 / (a0 + a1 d + a2 d^2): coefficients in [0, kMaxAttenuation], not all zero.
SceneProblem attenuation(std::string_view key, const Vec3& a) {
    if (SceneProblem p = nonNegativeVector(key, a, kMaxAttenuation)) return p;
    if (a == Vec3(0.0)) return {std::string(key), "attenuation [a0, a1, a2] must not be all zero"};
    return {};
}

SceneProblem nonZeroVector(std::string_view key, const Vec3& v) {
    if (SceneProblem p = finiteVector(key, v)) return p;
    if (glm::length(v) == 0.0) return {std::string(key), "must not be the zero vector"};
    return {};
}

SceneProblem unitVector(std::string_view key, const Vec3& v) {
    if (SceneProblem p = finiteVector(key, v)) return p;
    const double length = glm::length(v);
    if (!(std::abs(length - 1.0) <= kUnitLengthTolerance)) {
        std::ostringstream text;
        text << "must be a unit vector (length " << length << ")";
        return {std::string(key), text.str()};
    }
    return {};
}

// The problem with `key` prefixed by `path` ("spheres[2]" + "radius" -> "spheres[2].radius").
SceneProblem under(const std::string& path, SceneProblem p) {
    if (p) p.key = p.key.empty() ? path : path + "." + p.key;
    return p;
}

std::string indexed(const char* list, std::size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }

template <typename Primitive>
SceneProblem primitivesProblem(const char* list, const std::vector<Primitive>& primitives,
                               SceneProblem (*problemOf)(const Primitive&), std::size_t materials) {
    for (std::size_t i = 0; i < primitives.size(); ++i) {
        // The key text is built only for a problem: nothing per primitive otherwise.
        if (SceneProblem p = problemOf(primitives[i])) return under(indexed(list, i), std::move(p));
        if (primitives[i].material >= materials) {
            return {indexed(list, i) + ".material", "index " + std::to_string(primitives[i].material) +
                                                        " is out of range (the scene has " + std::to_string(materials) +
                                                        " materials)"};
        }
    }
    return {};
}

template <typename Light>
SceneProblem lightsProblem(const char* list, const std::vector<Light>& lights, SceneProblem (*problemOf)(const Light&)) {
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (SceneProblem p = problemOf(lights[i])) return under(indexed(list, i), std::move(p));
    }
    return {};
}

}  // namespace

SceneProblem colourProblem(const Vec3& colour) { return nonNegativeVector("", colour, kMaxColour); }

SceneProblem coordinateProblem(const Vec3& point) { return finiteVector("", point); }

std::size_t primitiveCount(const Scene& s) { return s.spheres.size() + s.triangles.size() + s.cones.size() + s.planes.size(); }

SceneProblem cameraProblem(const Camera& c) {
    if (SceneProblem p = firstOf({finiteVector("from", c.from), finiteVector("at", c.at), finiteVector("up", c.up)})) return p;
    if (!(c.fov > 0.0 && c.fov < 180.0)) return {"fov", "vertical field of view must be in (0, 180) degrees" + got(c.fov)};
    const Vec3 view = c.at - c.from;
    const double viewLength = glm::length(view), upLength = glm::length(c.up);
    if (viewLength == 0.0) return {"at", "must differ from camera.from"};
    if (!std::isfinite(viewLength)) return {"at", "too far from camera.from (the view vector's length overflows)"};
    if (upLength == 0.0) return {"up", "must not be the zero vector"};
    if (!std::isfinite(upLength)) return {"up", "too long (its length overflows)"};
    if (!(glm::length(glm::cross(view / viewLength, c.up / upLength)) >= 1e-9)) {
        return {"up", "must not be parallel to the viewing direction"};
    }
    return {};
}

SceneProblem imageSizeProblem(int width, int height) {
    return firstOf({inRange("width", width, 1, gpu::kMaxImageSide), inRange("height", height, 1, gpu::kMaxImageSide)});
}

SceneProblem renderProblem(const RenderSettings& s) {
    if (SceneProblem p = firstOf({inRange("max_depth", s.maxDepth, 0, kMaxRayDepth), inRange("min_weight", s.minWeight, 0.0, 1.0),
                                  attenuation("ray_attenuation", s.rayAttenuation)})) {
        return p;
    }
    // antialiasingProblem names the setting first: "max_spp must be a power of 2 ...".
    if (const std::string problem = antialiasingProblem(s.aa); !problem.empty()) {
        const std::size_t space = problem.find(' ');
        return {"aa." + problem.substr(0, space), problem.substr(space + 1)};
    }
    return {};
}

SceneProblem materialProblem(const Material& m) {
    if (SceneProblem p = firstOf({nonNegative("ka", m.ka, kMaxCoefficient), nonNegative("kd", m.kd, kMaxCoefficient),
                                  nonNegative("ks", m.ks, kMaxCoefficient), nonNegative("n", m.shininess, kMaxExponent),
                                  nonNegativeVector("diffuse", m.diffuse, kMaxColour),
                                  nonNegativeVector("specular", m.specular, kMaxColour), inRange("kr", m.kr, 0.0, 1.0),
                                  inRange("kt", m.kt, 0.0, 1.0), positive("ior", m.ior), inRange("ior", m.ior, kMinIor, kMaxIor)})) {
        return p;
    }
    // A shadow ray crossing this surface is filtered by kt * diffuse: more than 1 would amplify
    // the light at every crossing, without bound.
    for (int i = 0; i < 3; ++i) {
        if (!(m.kt * m.diffuse[i] <= 1.0)) {
            return {"diffuse", "element " + std::to_string(i) + " times kt must be <= 1 (a shadow ray through the surface would gain light)" +
                                   got(m.kt * m.diffuse[i])};
        }
    }
    return {};
}

SceneProblem pointLightProblem(const PointLight& l) {
    return firstOf({finiteVector("position", l.position), nonNegativeVector("intensity", l.intensity, kMaxColour),
                    attenuation("attenuation", l.attenuation)});
}

SceneProblem areaLightProblem(const AreaLight& l) {
    if (SceneProblem p = firstOf({finiteVector("corner", l.corner), nonZeroVector("edge_u", l.edgeU), nonZeroVector("edge_v", l.edgeV)})) {
        return p;
    }
    if (!(glm::length(glm::cross(glm::normalize(l.edgeU), glm::normalize(l.edgeV))) >= 1e-9)) {
        return {"edge_v", "must not be parallel to edge_u"};
    }
    if (l.samplesU < 1 || l.samplesU > kMaxAreaLightSamples || l.samplesV < 1 || l.samplesV > kMaxAreaLightSamples) {
        return {"samples", "each count must be in [1, " + std::to_string(kMaxAreaLightSamples) + "] (got " +
                               std::to_string(l.samplesU) + " x " + std::to_string(l.samplesV) + ")"};
    }
    return firstOf({nonNegativeVector("intensity", l.intensity, kMaxColour), attenuation("attenuation", l.attenuation)});
}

SceneProblem sphereProblem(const Sphere& s) {
    return firstOf({finiteVector("center", s.center), positive("radius", s.radius), inRange("radius", s.radius, kMinRadius, kMaxCoordinate)});
}

SceneProblem triangleProblem(const Triangle& t) {
    // Keys as literals: no string is built for a valid triangle.
    constexpr std::array<std::string_view, 3> vertexKeys{"vertices.0", "vertices.1", "vertices.2"};
    constexpr std::array<std::string_view, 3> normalKeys{"normals.0", "normals.1", "normals.2"};
    for (std::size_t k = 0; k < 3; ++k) {
        if (SceneProblem p = finiteVector(vertexKeys[k], t.vertex[k])) return p;
    }
    if (glm::length(glm::cross(t.vertex[1] - t.vertex[0], t.vertex[2] - t.vertex[0])) == 0.0) {
        return {"vertices", "degenerate triangle (zero area)"};
    }
    for (std::size_t k = 0; k < 3 && t.smooth; ++k) {
        if (SceneProblem p = unitVector(normalKeys[k], t.normal[k])) return p;
    }
    return {};
}

SceneProblem coneProblem(const Cone& c) {
    if (SceneProblem p = firstOf({finiteVector("base", c.base), finiteVector("apex", c.apex),
                                  nonNegative("base_radius", c.baseRadius, kMaxCoordinate),
                                  nonNegative("apex_radius", c.apexRadius, kMaxCoordinate)})) {
        return p;
    }
    if (c.baseRadius == 0.0 && c.apexRadius == 0.0) return {"apex_radius", "both radii are zero"};
    if (!(std::max(c.baseRadius, c.apexRadius) >= kMinRadius)) {
        return {c.baseRadius >= c.apexRadius ? "base_radius" : "apex_radius",
                "the larger radius must be >= " + formatted(kMinRadius) + got(std::max(c.baseRadius, c.apexRadius))};
    }
    if (glm::length(c.apex - c.base) == 0.0) return {"apex", "must differ from base"};
    return {};
}

SceneProblem planeProblem(const Plane& p) {
    return firstOf({finiteVector("point", p.point), unitVector("normal", p.normal)});
}

SceneProblem sceneProblem(const Scene& s) {
    if (SceneProblem p = firstOf({under("camera", cameraProblem(s.camera)), under("image", imageSizeProblem(s.width, s.height)),
                                  under("background", colourProblem(s.background)), under("ambient", colourProblem(s.ambient)),
                                  under("render", renderProblem(s.render))})) {
        return p;
    }
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        const Material& m = s.materials[i];
        if (SceneProblem p = materialProblem(m)) {
            return under(m.name.empty() ? indexed("materials", i) : "materials." + m.name, std::move(p));
        }
    }
    const std::size_t materials = s.materials.size();
    return firstOf({lightsProblem("point_lights", s.pointLights, pointLightProblem),
                    lightsProblem("area_lights", s.areaLights, areaLightProblem),
                    primitivesProblem("spheres", s.spheres, sphereProblem, materials),
                    primitivesProblem("triangles", s.triangles, triangleProblem, materials),
                    primitivesProblem("cones", s.cones, coneProblem, materials),
                    primitivesProblem("planes", s.planes, planeProblem, materials)});
}

void requireValidScene(const Scene& scene, const std::string& where) {
    if (SceneProblem p = sceneProblem(scene)) throw SceneError(where + ": " + p.message());
}

}  // namespace eclair
