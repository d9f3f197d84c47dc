#include "scene/ray_tree_comparison.h"

#include <algorithm>
#include <cmath>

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
    out.nodes.push_back({.path = path, .cpu = &cpu, .gpu = &gpu, .values = valuesOf(cpu, gpu)});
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
