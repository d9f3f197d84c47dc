// ray_tree.h — one camera sample's Whitted ray tree as the lecture draws it, node by node with
// every term of the local model: what `eclair explain` prints. Filled by the CPU reference
// (cpu/cpu_renderer.h, CpuRenderer::explainSample); plain data, no renderer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace eclair {

enum class RayNodeKind { Camera, Reflected, Refracted, TirMirror };

// Why a child ray was not traced.
enum class RayCut { None, MaxDepth, MinWeight };

const char* rayNodeKindName(RayNodeKind kind);  // "camera", "reflected", "refracted", "TIR mirror"
const char* rayCutName(RayCut cut);             // "", "max_depth", "min_weight"

// A surface the shadow ray crossed, filtering the light by kt·Sd per crossing.
struct ShadowOccluder {
    std::string primitive;  // "sphere", "triangle", "cone", "plane"
    std::uint32_t index = 0;  // into the scene's list of that kind
    std::string material;
    int crossings = 0;
};

// One light's share of a node's local colour. An area light is one entry for all its samples:
// nDotL, vDotR, attenuation, transmittance and w are their means over the samples in front of
// the surface, diffuse and specular their sums.
struct LightTerm {
    bool area = false;
    std::uint32_t index = 0;  // into scene.pointLights or scene.areaLights
    int samples = 1;          // light samples (area: samplesU * samplesV)
    int samplesInFront = 0;   // samples with N·L > 0
    int samplesLit = 0;       // samples in front whose shadow ray let some light through
    double nDotL = 0.0;
    double vDotR = 0.0;
    double attenuation = 1.0;  // f(d) of the light
    Vec3 transmittance{1.0};   // shadow ray: 1 unblocked, 0 blocked, kt·Sd products when filtered
    double w = 0.0;            // the specular weight: ks, or W(θ) with Fresnel
    bool fresnel = false;
    Vec3 diffuse{0.0};         // f(d) Il T kd Sd (N·L)
    Vec3 specular{0.0};        // f(d) Il T W Ss (V·R)^n
    std::vector<ShadowOccluder> occluders;  // of the last sample that crossed any (filtered or blocked)
};

struct RayNode {
    RayNodeKind kind = RayNodeKind::Camera;
    int depth = 0;
    double weight = 1.0;  // product of the (1 - kt) kr and kt factors along the path
    Vec3 origin{0.0};
    Vec3 direction{0.0};
    RayCut cut = RayCut::None;  // a cut node was not traced: only kind, depth, weight and rays are set

    bool hit = false;
    std::string primitive;      // "sphere", "triangle", "cone", "plane"
    std::uint32_t index = 0;    // into the scene's list of that kind
    std::string material;
    double distance = 0.0;
    double rayAttenuation = 1.0;  // f(d) of render.ray_attenuation (1 for the camera ray)
    Vec3 point{0.0};
    Vec3 normal{0.0};           // the shading normal, facing the ray

    Vec3 ambient{0.0};          // ka Sd ⊙ Ia
    std::vector<LightTerm> lights;
    Vec3 local{0.0};            // ambient + every light's diffuse and specular
    double kt = 0.0;
    double mirrorFactor = 0.0;  // (1 - kt) kr, plus kt on total internal reflection
    double refractFactor = 0.0; // kt, or 0 on total internal reflection
    bool totalInternalReflection = false;
    Vec3 reflected{0.0};        // I_refl: what the mirror child returned (0 when not traced)
    Vec3 refracted{0.0};        // I_trans: what the refracted child returned
    // I = f(d) ((1 - kt) local + mirrorFactor I_refl + refractFactor I_trans); background on a miss.
    Vec3 intensity{0.0};
    std::vector<RayNode> children;
};

// Where a sample was taken: pixel, sample index (-1: the pixel centre) and film position.
struct ExplainedSample {
    int x = 0, y = 0;
    int sample = -1;
    double filmX = 0.0, filmY = 0.0;  // pixels from the image's top-left corner
    RayNode root;
};

}  // namespace eclair
