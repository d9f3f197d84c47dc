// scene.h — the host-side scene model, shared by both backends. Plain data in double precision;
// what a valid value is lies in scene_validation.h (finite, in range, references resolved), and
// every loaded scene and every command-line override passes it before a backend sees it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/display_transfer.h"

namespace eclair {

using Vec3 = glm::dvec3;

// Pinhole camera; fov is the vertical field of view in degrees, edge to edge.
struct Camera {
    Vec3 from{0.0, 0.0, -5.0};
    Vec3 at{0.0, 0.0, 0.0};
    Vec3 up{0.0, 1.0, 0.0};
    double fov = 40.0;
};

// Antialiasing: how many camera rays each pixel gets and where (docs/antialiasing.md). Every mode
// estimates the box-filtered pixel average; uniform and adaptive average samples clamped to [0, 1]
// (display-referred), at Owen-scrambled Sobol' positions (host/scene/pixel_sampler.h).
enum class AaMode { None, Uniform, Adaptive };

struct Antialiasing {
    AaMode mode = AaMode::None;  // none: one ray through the pixel centre
    int spp = 16;                // uniform: samples per pixel
    int baseSpp = 2;             // adaptive: first pass, 1, 2 or 4
    int maxSpp = 32;             // adaptive: most samples a pixel gets, a power of 2 above baseSpp
    double threshold = 1.0 / 32.0;  // adaptive: sRGB difference (per channel) that refines
    int sweepUps = 2;            // adaptive: levels at maxSpp for what propagation finds late, 0 to 2
    bool denseBlocks = true;     // adaptive: blocks mostly listed by the base pass go uniform 16 (antialiasing.h)
    bool steppedRefinement = true;  // adaptive: agreeing pixels found by propagation double their samples (render_limits.h)
    bool thinFeatures = true;    // adaptive: pixels that may show a sub-sample-spacing primitive are listed (thin_features.h)
    std::uint32_t seed = 0;      // scrambles the sample positions (independent renders)
};

struct RenderSettings {
    int maxDepth = 5;                      // primary rays have depth 0
    double minWeight = 0.0;                // cut-off on the product of kr/kt factors
    Vec3 rayAttenuation{1.0, 0.0, 0.0};    // f(d) applied to child rays (a0, a1, a2)
    bool shadows = true;                   // trace shadow rays
    Antialiasing aa;
};

struct Material {
    std::string name;
    double ka = 0.1;
    double kd = 0.7;
    double ks = 0.2;
    double shininess = 32.0;               // Phong exponent n
    Vec3 diffuse{1.0, 1.0, 1.0};           // Sd
    Vec3 specular{1.0, 1.0, 1.0};          // Ss
    double kr = 0.0;
    double kt = 0.0;
    double ior = 1.0;
    bool fresnel = false;                  // W(theta) by Schlick instead of constant ks
};

struct PointLight {
    Vec3 position{0.0};
    Vec3 intensity{1.0};
    Vec3 attenuation{1.0, 0.0, 0.0};
};

// A parallelogram corner + s*edgeU + t*edgeV, sampled as samplesU x samplesV point lights at the
// cell centres, each with intensity / (samplesU * samplesV).
struct AreaLight {
    Vec3 corner{0.0};
    Vec3 edgeU{1.0, 0.0, 0.0};
    Vec3 edgeV{0.0, 0.0, 1.0};
    int samplesU = 4;
    int samplesV = 4;
    Vec3 intensity{1.0};
    Vec3 attenuation{1.0, 0.0, 0.0};
};

struct Sphere {
    Vec3 center{0.0};
    double radius = 1.0;
    std::uint32_t material = 0;
};

// Triangle with vertices in counter-clockwise order seen from the front (the winding normal
// (v1 - v0) x (v2 - v0) points to the outside, for refraction). With `smooth`, shading uses the
// normals interpolated from `normal` (unit, on the outside); otherwise the geometric normal.
struct Triangle {
    std::array<Vec3, 3> vertex{};
    std::array<Vec3, 3> normal{};
    bool smooth = false;
    std::uint32_t material = 0;
};

// Open truncated cone (no end caps) from the disc of radius baseRadius at `base` to the disc of
// radius apexRadius at `apex`; a cylinder when the radii are equal. The outside is away from the
// axis.
struct Cone {
    Vec3 base{0.0};
    double baseRadius = 1.0;
    Vec3 apex{0.0, 1.0, 0.0};
    double apexRadius = 1.0;
    std::uint32_t material = 0;
};

// Infinite plane; the unit normal points to the outside (for refraction).
struct Plane {
    Vec3 point{0.0};
    Vec3 normal{0.0, 1.0, 0.0};
    std::uint32_t material = 0;
};

struct Scene {
    std::string sourcePath;                // file it was loaded from (for messages)
    Camera camera;
    int width = 320;
    int height = 240;
    Transfer transfer = Transfer::Srgb;    // image.transfer: PNG encoding; NFF scenes: linear
    Vec3 background{0.0};
    Vec3 ambient{0.0};
    RenderSettings render;
    std::vector<Material> materials;
    std::vector<PointLight> pointLights;
    std::vector<AreaLight> areaLights;
    std::vector<Sphere> spheres;
    std::vector<Triangle> triangles;
    std::vector<Cone> cones;
    std::vector<Plane> planes;
    std::vector<std::string> notes;        // loader remarks worth printing (e.g. dropped faces)
};

}  // namespace eclair
