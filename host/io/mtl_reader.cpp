#include "io/mtl_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

#include <glm/common.hpp>

#include "io/text_file.h"
#include "scene/errors.h"
#include "scene/scene_validation.h"

namespace eclair {
namespace {

// One newmtl block as written, with the MTL defaults.
struct MtlEntry {
    std::string name;
    Vec3 ka{0.0}, kd{0.0}, ks{0.0};
    double ns = 1.0, ni = 1.0;
    double dissolve = 1.0;  // d, or 1 - Tr where no d is given (d wins)
    bool hasD = false;
    int illum = 0;
};

double largest(const Vec3& v) { return std::max({v.x, v.y, v.z}); }

Material toMaterial(const MtlEntry& e, const std::string& where) {
    Material m;
    m.name = e.name;
    m.diffuse = glm::max(e.kd, Vec3(0.0));
    m.kd = 1.0;
    m.specular = glm::max(e.ks, Vec3(0.0));
    m.ks = 1.0;
    m.shininess = std::max(0.0, e.ns);
    m.ka = std::clamp(largest(e.ka), 0.0, 1.0);
    m.ior = e.ni > 0 ? e.ni : 1.0;
    const double reflectivity = std::clamp(largest(e.ks), 0.0, 1.0);
    const double transparency = std::clamp(1.0 - e.dissolve, 0.0, 1.0);
    switch (e.illum) {
    case 0:  // colour on, ambient off: Eclair has no emission, shaded as illum 1
    case 1: m.ks = 0.0; break;
    case 2: break;
    case 3: m.kr = reflectivity; break;                                   // reflection, ray traced
    case 4: case 6: case 9: m.kr = reflectivity; m.kt = transparency; break;  // glass
    case 5: m.kr = reflectivity; m.fresnel = true; break;                  // Fresnel mirror
    case 7: m.kr = reflectivity; m.kt = transparency; m.fresnel = true; break;
    case 8: m.kr = reflectivity; break;                                    // reflection, no ray trace
    default:
        throw SceneError(where + ": material \"" + e.name + "\": illum " + std::to_string(e.illum) +
                         " is not supported (0-9 are)");
    }
    // What the values above make together (kt times Kd, say) is checked as the model's rule.
    if (SceneProblem p = materialProblem(m)) throw SceneError(where + ": material \"" + e.name + "\": " + p.message());
    return m;
}

}  // namespace

std::vector<Material> parseMtl(std::string_view text, const std::string& source) {
    std::vector<Material> materials;
    std::optional<MtlEntry> entry;
    std::string entryWhere;  // "file:line" of the entry's newmtl, for the illum error
    forEachLine(text, [&](std::string_view line, int lineNumber) {
        const std::string where = source + ":" + std::to_string(lineNumber);
        auto fail = [&](const std::string& message) { throw SceneError(where + ": " + message); };
        if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        const std::vector<std::string_view> w = splitWords(line);
        if (w.empty()) return;
        auto number = [&](std::size_t i) {
            double v = 0.0;
            if (!parseNumber(w[i], v)) fail("expected a number, got \"" + std::string(w[i]) + "\"");
            if (!std::isfinite(v)) fail("not a finite number: \"" + std::string(w[i]) + "\"");
            // Colours, exponents and indices alike (docs/scene-format.md, "Limits").
            if (!(std::abs(v) <= kMaxColour)) {
                fail(std::string(w[0]) + ": \"" + std::string(w[i]) + "\" is out of range (at most " + formatNumber(kMaxColour) + ")");
            }
            return v;
        };
        auto one = [&] {
            if (w.size() != 2) fail(std::string(w[0]) + " needs 1 number, got " + std::to_string(w.size() - 1));
            return number(1);
        };
        // "Kd r g b", or "Kd r" for a grey (g = b = r).
        auto colour = [&] {
            if (w.size() != 2 && w.size() != 4) {
                fail(std::string(w[0]) + " needs 1 or 3 numbers, got " + std::to_string(w.size() - 1));
            }
            return w.size() == 2 ? Vec3(number(1)) : Vec3(number(1), number(2), number(3));
        };
        if (w[0] == "newmtl") {
            if (entry) materials.push_back(toMaterial(*entry, entryWhere));
            const std::string name(trimmed(line.substr(line.find("newmtl") + 6)));
            if (name.empty()) fail("newmtl names no material");
            entry = MtlEntry{};
            entry->name = name;
            entryWhere = where;
            return;
        }
        static constexpr std::string_view kUsed[] = {"Ka", "Kd", "Ks", "Ns", "Ni", "d", "Tr", "illum"};
        if (std::find(std::begin(kUsed), std::end(kUsed), w[0]) == std::end(kUsed)) return;  // maps, Ke, Tf, ...
        if (!entry) fail(std::string(w[0]) + " before any newmtl");
        MtlEntry& e = *entry;
        if (w[0] == "Ka") e.ka = colour();
        else if (w[0] == "Kd") e.kd = colour();
        else if (w[0] == "Ks") e.ks = colour();
        else if (w[0] == "Ns") e.ns = one();
        else if (w[0] == "Ni") {
            e.ni = one();
            if (e.ni > 0.0 && !(e.ni >= kMinIor && e.ni <= kMaxIor)) {  // 0 or less reads as 1
                fail("Ni must be in [" + formatNumber(kMinIor) + ", " + formatNumber(kMaxIor) + "] (got " + formatNumber(e.ni) + ")");
            }
        }
        else if (w[0] == "d") e.dissolve = one(), e.hasD = true;
        else if (w[0] == "Tr") {
            const double tr = one();
            if (!e.hasD) e.dissolve = 1.0 - tr;
        } else {
            if (w.size() != 2) fail("illum needs 1 integer, got " + std::to_string(w.size() - 1));
            auto [end, ec] = std::from_chars(w[1].data(), w[1].data() + w[1].size(), e.illum);
            if (ec != std::errc() || end != w[1].data() + w[1].size()) {
                fail("illum: expected an integer, got \"" + std::string(w[1]) + "\"");
            }
        }
    });
    if (entry) materials.push_back(toMaterial(*entry, entryWhere));
    return materials;
}

}  // namespace eclair
