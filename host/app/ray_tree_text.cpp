#include "app/ray_tree_text.h"

#include <cstdio>

#include "app/number_text.h"

namespace eclair {
namespace {

std::string number(double v) { return numberText(v); }

std::string vec(const Vec3& v) {
    std::string s = "(";
    s += number(v.x);
    s += ", ";
    s += number(v.y);
    s += ", ";
    s += number(v.z);
    s += ')';
    return s;
}

std::string lightName(const LightTerm& light) {
    return (light.area ? "area light " : "point light ") + std::to_string(light.index);
}

void lightLines(std::string& out, const std::string& pad, const LightTerm& light) {
    out += pad + lightName(light);
    if (light.area) {
        out += " (" + std::to_string(light.samples) + " samples, " + std::to_string(light.samplesInFront) +
               " in front, " + std::to_string(light.samplesLit) + " lit; means over those in front)";
    }
    out += ":\n";
    if (light.samplesInFront == 0) {
        out += pad + "  behind the surface: N·L " + (light.area ? "<= 0" : number(light.nDotL)) + ", no contribution\n";
        return;
    }
    out += pad + "  N·L " + number(light.nDotL) + "   V·R " + number(light.vDotR) + "   f(d) " + number(light.attenuation) + "\n";
    out += pad + "  shadow transmittance " + vec(light.transmittance);
    if (light.occluders.empty()) {
        out += light.transmittance == Vec3(1.0) ? " (unoccluded)\n" : "\n";
    } else {
        out += ", through";
        for (const ShadowOccluder& o : light.occluders) {
            out += " " + o.primitive + " " + std::to_string(o.index) + " '" + o.material + "'";
            if (o.crossings > 1) out += " x" + std::to_string(o.crossings);
        }
        out += "\n";
    }
    out += pad + "  " + (light.fresnel ? "W(θ) " : "ks ") + number(light.w) + "\n";
    out += pad + "  diffuse  " + vec(light.diffuse) + "\n";
    out += pad + "  specular " + vec(light.specular) + "\n";
}

void nodeText(std::string& out, const RayNode& node, int indent) {
    const std::string pad(std::size_t(indent) * 4, ' ');
    out += pad + rayNodeKindName(node.kind) + " ray, depth " + std::to_string(node.depth) + ", weight " +
           number(node.weight);
    if (node.cut != RayCut::None) {
        out += ": cut by " + std::string(rayCutName(node.cut)) + ", not traced\n";
        return;
    }
    out += "\n";
    const std::string in = pad + "  ";
    out += in + "origin " + vec(node.origin) + "  direction " + vec(node.direction) + "\n";
    if (!node.hit) {
        out += in + "miss: background " + vec(node.intensity) + "\n";
        return;
    }
    out += in + "hit " + node.primitive + " " + std::to_string(node.index) + " '" + node.material + "' at distance " +
           number(node.distance) + ", point " + vec(node.point) + ", normal " + vec(node.normal) + "\n";
    out += in + "ambient ka·Sd⊙Ia " + vec(node.ambient) + "\n";
    for (const LightTerm& light : node.lights) lightLines(out, in, light);
    out += in + "local " + vec(node.local) + "\n";
    out += in + "kt " + number(node.kt) + ", mirror factor " + number(node.mirrorFactor) + ", refracted factor " +
           number(node.refractFactor) + (node.totalInternalReflection ? " (total internal reflection)" : "") + "\n";
    if (node.mirrorFactor > 0.0) out += in + "I_refl  " + vec(node.reflected) + "\n";
    if (node.refractFactor > 0.0) out += in + "I_trans " + vec(node.refracted) + "\n";
    if (node.depth > 0) out += in + "ray attenuation f(d) " + number(node.rayAttenuation) + "\n";
    out += in + "I = " + (node.depth > 0 ? "f(d) " : "") + "((1 - kt) local + mirror I_refl + refracted I_trans) = " +
           vec(node.intensity) + "\n";
    for (const RayNode& child : node.children) nodeText(out, child, indent + 1);
}

}  // namespace

std::string rayTreeText(const ExplainedSample& sample) {
    std::string out = "pixel (" + std::to_string(sample.x) + ", " + std::to_string(sample.y) + "), " +
                      (sample.sample < 0 ? std::string("centre") : "sample " + std::to_string(sample.sample)) +
                      " at film (" + number(sample.filmX) + ", " + number(sample.filmY) + ")\n";
    nodeText(out, sample.root, 0);
    out += "pixel sample intensity " + vec(sample.root.intensity) + "\n";
    return out;
}

namespace {

// "name  cpu | gpu | difference", the name padded to `width`.
void comparedLine(std::string& out, const char* pad, int width, const ComparedValue& v) {
    const std::string cpu = v.vector ? vec(v.cpu) : number(v.cpu.x);
    const std::string gpu = v.vector ? vec(v.gpu) : number(v.gpu.x);
    char name[32];
    std::snprintf(name, sizeof name, "%-*s", width, v.name);
    out += pad + std::string(name) + cpu + " | " + gpu + " | " + number(v.difference) + "\n";
}

}  // namespace

std::string rayTreeComparisonText(const RayTreeComparison& comparison, const std::string& device) {
    std::string out = "\nGPU (" + device + ", float) beside the CPU reference, node by node: cpu | gpu | max |gpu - cpu|\n";
    for (const ComparedNode& node : comparison.nodes) {
        out += node.path + " (depth " + std::to_string(node.gpu->depth) + ", " +
               (node.gpu->hit ? node.gpu->primitive + " " + std::to_string(node.gpu->index) : std::string("miss")) + ")\n";
        for (const ComparedValue& v : node.values) comparedLine(out, "  ", 10, v);
        for (const ComparedLight& light : node.lights) {
            out += std::string("  ") + (light.area ? "area light " : "point light ") + std::to_string(light.index) + "\n";
            for (const ComparedValue& v : light.values) comparedLine(out, "    ", 14, v);
        }
    }
    for (const std::string& p : comparison.problems) out += "mismatch: " + p + "\n";
    return out;
}

}  // namespace eclair
