#include "scene/ray_tree_comparison.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <glm/common.hpp>

namespace eclair {
namespace {

bool isMirror(const RayNode& n) { return n.kind != RayNodeKind::Refracted; }

ComparedValue scalar(const char* name, double cpu, double gpu) {
    return {.name = name, .vector = false, .cpu = Vec3(cpu, 0.0, 0.0), .gpu = Vec3(gpu, 0.0, 0.0),
            .difference = std::abs(gpu - cpu)};
}

ComparedValue vector(const char* name, const Vec3& cpu, const Vec3& gpu) {
    const Vec3 d = glm::abs(gpu - cpu);
    return {.name = name, .vector = true, .cpu = cpu, .gpu = gpu, .difference = std::max({d.x, d.y, d.z})};
}

std::vector<ComparedValue> valuesOf(const RayNode& cpu, const RayNode& gpu) {
    std::vector<ComparedValue> v{scalar("weight", cpu.weight, gpu.weight), vector("origin", cpu.origin, gpu.origin),
                                 vector("direction", cpu.direction, gpu.direction)};
    if (!cpu.hit || !gpu.hit) return v;
    v.push_back(scalar("distance", cpu.distance, gpu.distance));
    v.push_back(vector("ambient", cpu.ambient, gpu.ambient));
    v.push_back(vector("local", cpu.local, gpu.local));
    v.push_back(scalar("kt", cpu.kt, gpu.kt));
    if (gpu.mirrorFactor >= 0.0) {  // the kernel computes the child factors only below max_depth
        v.push_back(scalar("mirror", cpu.mirrorFactor, gpu.mirrorFactor));
        v.push_back(scalar("refract", cpu.refractFactor, gpu.refractFactor));
    }
    return v;
}

std::string lightName(const LightTerm& l) { return (l.area ? "area light " : "point light ") + std::to_string(l.index); }

ComparedLight compareLight(const LightTerm& cpu, const LightTerm& gpu) {
    ComparedLight out{.area = cpu.area, .index = cpu.index, .values = {scalar("n_dot_l", cpu.nDotL, gpu.nDotL)}};
    if (cpu.samplesInFront == 0) return out;  // behind the surface: no other term computed
    out.values.push_back(scalar("v_dot_r", cpu.vDotR, gpu.vDotR));
    out.values.push_back(scalar("attenuation", cpu.attenuation, gpu.attenuation));
    out.values.push_back(vector("transmittance", cpu.transmittance, gpu.transmittance));
    out.values.push_back(scalar("w", cpu.w, gpu.w));
    out.values.push_back(vector("diffuse", cpu.diffuse, gpu.diffuse));
    out.values.push_back(vector("specular", cpu.specular, gpu.specular));
    return out;
}

// Pairs the nodes' light terms by light; a light in one node only, or a different count of
// samples in front, is a problem.
std::vector<ComparedLight> compareLights(const RayNode& cpu, const RayNode& gpu, const std::string& path,
                                         RayTreeComparison& out) {
    std::vector<ComparedLight> lights;
    for (const LightTerm& c : cpu.lights) {
        const auto g = std::find_if(gpu.lights.begin(), gpu.lights.end(),
                                    [&](const LightTerm& l) { return l.area == c.area && l.index == c.index; });
        if (g == gpu.lights.end()) {
            out.problems.push_back(path + ": " + lightName(c) + " has CPU terms, no GPU terms");
            continue;
        }
        if (g->samplesInFront != c.samplesInFront) {
            out.problems.push_back(path + ": " + lightName(c) + " has " + std::to_string(g->samplesInFront) +
                                   " GPU samples in front, " + std::to_string(c.samplesInFront) + " CPU samples");
        }
        lights.push_back(compareLight(c, *g));
    }
    for (const LightTerm& g : gpu.lights) {
        const bool paired = std::any_of(cpu.lights.begin(), cpu.lights.end(),
                                        [&](const LightTerm& l) { return l.area == g.area && l.index == g.index; });
        if (!paired) out.problems.push_back(path + ": " + lightName(g) + " has GPU terms, no CPU terms");
    }
    return lights;
}

void compareNodes(const RayNode& cpu, const RayNode& gpu, const std::string& path, RayTreeComparison& out) {
    if (cpu.kind != gpu.kind || cpu.depth != gpu.depth) {
        out.problems.push_back(path + ": the GPU node is " + rayNodeKindName(gpu.kind) + " at depth " +
                               std::to_string(gpu.depth) + ", the CPU's " + rayNodeKindName(cpu.kind) + " at depth " +
                               std::to_string(cpu.depth));
    }
    if (cpu.hit != gpu.hit || (cpu.hit && (cpu.primitive != gpu.primitive || cpu.index != gpu.index))) {
        auto seen = [](const RayNode& n) { return n.hit ? n.primitive + " " + std::to_string(n.index) : std::string("nothing"); };
        out.problems.push_back(path + ": the GPU ray hit " + seen(gpu) + ", the CPU's " + seen(cpu));
    }
    std::vector<ComparedLight> lights;
    if (cpu.hit && gpu.hit) lights = compareLights(cpu, gpu, path, out);
    out.nodes.push_back({.path = path, .cpu = &cpu, .gpu = &gpu, .values = valuesOf(cpu, gpu), .lights = std::move(lights)});
    for (const bool mirror : {true, false}) {
        const RayNode* c = nullptr;
        const RayNode* g = nullptr;
        for (const RayNode& child : cpu.children) {
            if (isMirror(child) == mirror && child.cut == RayCut::None) c = &child;
        }
        for (const RayNode& child : gpu.children) {
            if (isMirror(child) == mirror) g = &child;
        }
        const std::string name = path + (mirror ? "/reflected" : "/refracted");
        if (c && g) compareNodes(*c, *g, name, out);
        else if (c) out.problems.push_back(name + ": traced by the CPU, not by the GPU");
        else if (g) out.problems.push_back(name + ": traced by the GPU, not by the CPU");
    }
}

}  // namespace

RayTreeComparison compareRayTrees(const RayNode& cpu, const RayNode& gpu) {
    RayTreeComparison out;
    compareNodes(cpu, gpu, "camera", out);
    return out;
}

}  // namespace eclair
