#include "io/obj_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <glm/geometric.hpp>
#include <tiny_obj_loader.h>

#include "io/text_file.h"
#include "scene/aabb.h"
#include "scene/errors.h"
#include "scene/polygon_triangulation.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

std::vector<std::string_view> splitWords(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        std::size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

bool parseIndex(std::string_view w, long& value) {
    auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
    return ec == std::errc() && end == w.data() + w.size();
}

// A line-numbered check of what tinyobjloader accepts silently: numbers (finite, well formed),
// face sizes and index ranges. Returns the .mtl files named by `mtllib`, with their lines.
struct MtlReference {
    std::string name;
    int line;
};

std::vector<MtlReference> validateObj(const std::string& text, const std::string& source) {
    std::vector<MtlReference> mtllibs;
    long vertices = 0, texcoords = 0, normals = 0;
    int lineNumber = 0;
    std::size_t pos = 0;
    auto fail = [&](const std::string& message) -> void {
        throw SceneError(source + ":" + std::to_string(lineNumber) + ": " + message);
    };
    auto checkIndex = [&](std::string_view w, long count, const char* kind) {
        long index = 0;
        if (!parseIndex(w, index) || index == 0) fail(std::string("bad ") + kind + " index \"" + std::string(w) + "\"");
        long resolved = index > 0 ? index : count + index + 1;
        if (resolved < 1 || resolved > count) {
            fail(std::string("face refers to ") + kind + " " + std::to_string(index) + " but " +
                 std::to_string(count) + " are defined so far");
        }
    };
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string_view line(text.data() + pos, end - pos);
        pos = end + 1;
        ++lineNumber;
        if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        std::vector<std::string_view> w = splitWords(line);
        if (w.empty()) continue;
        if (w[0] == "v" || w[0] == "vn" || w[0] == "vt") {
            std::size_t need = w[0] == "vt" ? 1 : 3;
            if (w.size() < need + 1) fail(std::string(w[0]) + " needs " + std::to_string(need) + " numbers");
            for (std::size_t i = 1; i < w.size(); ++i) {
                double v;
                if (!parseNumber(w[i], v)) fail("expected a number, got \"" + std::string(w[i]) + "\"");
                if (!std::isfinite(v)) fail("not a finite number: \"" + std::string(w[i]) + "\"");
            }
            (w[0] == "v" ? vertices : w[0] == "vn" ? normals : texcoords)++;
        } else if (w[0] == "f") {
            if (w.size() < 4) fail("a face needs at least 3 vertices, got " + std::to_string(w.size() - 1));
            for (std::size_t i = 1; i < w.size(); ++i) {
                std::string_view corner = w[i];
                std::size_t s1 = corner.find('/');
                checkIndex(corner.substr(0, s1), vertices, "vertex");
                if (s1 == std::string_view::npos) continue;
                std::size_t s2 = corner.find('/', s1 + 1);
                std::string_view vt = corner.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
                if (!vt.empty()) checkIndex(vt, texcoords, "texture coordinate");
                if (s2 != std::string_view::npos) checkIndex(corner.substr(s2 + 1), normals, "normal");
            }
        } else if (w[0] == "mtllib") {
            if (w.size() < 2) fail("mtllib names no file");
            // A file name may contain spaces: take the rest of the line.
            std::string_view rest = line.substr(line.find("mtllib") + 6);
            std::string name(rest);
            name.erase(0, name.find_first_not_of(" \t"));
            name.erase(name.find_last_not_of(" \t\r") + 1);
            mtllibs.push_back({name, lineNumber});
        }
    }
    return mtllibs;
}

// The .mtl next to the OBJ; files made on case-insensitive systems often differ in case only.
fs::path findMtl(const fs::path& directory, const MtlReference& ref, const std::string& source) {
    fs::path exact = directory / ref.name;
    if (fs::exists(exact)) return exact;
    std::string lower = ref.name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(directory.empty() ? fs::path(".") : directory, ec)) {
        std::string candidate = entry.path().filename().string();
        std::transform(candidate.begin(), candidate.end(), candidate.begin(),
                       [](unsigned char c) { return char(std::tolower(c)); });
        if (candidate == lower) return entry.path();
    }
    throw SceneError(source + ":" + std::to_string(ref.line) + ": mtllib: material file \"" +
                     ref.name + "\" not found in " + (directory.empty() ? fs::path(".") : directory).string());
}

double largest(const tinyobj::real_t v[3]) { return std::max({double(v[0]), double(v[1]), double(v[2])}); }

Vec3 colour(const tinyobj::real_t v[3]) { return {double(v[0]), double(v[1]), double(v[2])}; }

Material fromMtl(const tinyobj::material_t& mtl, const std::string& source) {
    Material m;
    m.name = mtl.name;
    m.diffuse = glm::max(colour(mtl.diffuse), Vec3(0.0));
    m.kd = 1.0;
    m.specular = glm::max(colour(mtl.specular), Vec3(0.0));
    m.ks = 1.0;
    m.shininess = std::max(0.0, double(mtl.shininess));
    m.ka = std::clamp(largest(mtl.ambient), 0.0, 1.0);
    m.ior = mtl.ior > 0 ? double(mtl.ior) : 1.0;
    const double reflectivity = std::clamp(largest(mtl.specular), 0.0, 1.0);
    const double transparency = std::clamp(1.0 - double(mtl.dissolve), 0.0, 1.0);  // d, or 1 - Tr
    switch (mtl.illum) {
    case 0:  // colour on, ambient off: Eclair has no emission, shaded as illum 1
    case 1: m.ks = 0.0; break;
    case 2: break;
    case 3: m.kr = reflectivity; break;                                   // reflection, ray traced
    case 4: case 6: case 9: m.kr = reflectivity; m.kt = transparency; break;  // glass
    case 5: m.kr = reflectivity; m.fresnel = true; break;                  // Fresnel mirror
    case 7: m.kr = reflectivity; m.kt = transparency; m.fresnel = true; break;
    case 8: m.kr = reflectivity; break;                                    // reflection, no ray trace
    default:
        throw SceneError(source + ": material \"" + mtl.name + "\": illum " +
                         std::to_string(mtl.illum) + " is not supported (0-9 are)");
    }
    return m;
}

}  // namespace

Scene readObj(const std::string& path) {
    const fs::path file(path);
    const std::string text = readTextFile(path, "OBJ file");
    const std::vector<MtlReference> mtllibs = validateObj(text, path);
    std::string mtlText;
    for (const MtlReference& ref : mtllibs) {
        fs::path mtl = findMtl(file.parent_path(), ref, path);
        mtlText += readTextFile(mtl.string(), "material file") + "\n";
    }

    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(text, mtlText, config) || !reader.Error().empty()) {
        std::string error = reader.Error();
        while (!error.empty() && (error.back() == '\n' || error.back() == '\r')) error.pop_back();
        throw SceneError(path + ": " + (error.empty() ? "cannot parse OBJ" : error));
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();

    Scene scene;
    scene.sourcePath = path;
    for (const tinyobj::material_t& m : reader.GetMaterials()) scene.materials.push_back(fromMtl(m, path));
    const std::uint32_t defaultMaterial = static_cast<std::uint32_t>(scene.materials.size());
    bool usedDefault = false;

    auto position = [&](int i) {
        std::size_t k = 3 * static_cast<std::size_t>(i);
        return Vec3(attrib.vertices[k], attrib.vertices[k + 1], attrib.vertices[k + 2]);
    };
    auto normalAt = [&](int i) {
        std::size_t k = 3 * static_cast<std::size_t>(i);
        return Vec3(attrib.normals[k], attrib.normals[k + 1], attrib.normals[k + 2]);
    };
    std::size_t triangleCount = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        for (unsigned char n : shape.mesh.num_face_vertices) triangleCount += n >= 3 ? n - 2u : 0u;
    }
    scene.triangles.reserve(triangleCount);
    std::size_t dropped = 0;
    std::vector<Vec3> points, normals;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        std::size_t offset = 0;
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            const std::size_t count = shape.mesh.num_face_vertices[f];
            points.clear();
            normals.clear();
            bool smooth = true;
            for (std::size_t k = 0; k < count; ++k) {
                const tinyobj::index_t& index = shape.mesh.indices[offset + k];
                points.push_back(position(index.vertex_index));
                if (index.normal_index < 0) {
                    smooth = false;
                } else {
                    Vec3 n = normalAt(index.normal_index);
                    double length = glm::length(n);
                    if (!(length > 0.0)) smooth = false;
                    normals.push_back(length > 0.0 ? n / length : n);
                }
            }
            offset += count;
            int materialId = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
            std::uint32_t material = materialId >= 0 && std::size_t(materialId) < scene.materials.size()
                                         ? static_cast<std::uint32_t>(materialId)
                                         : defaultMaterial;
            usedDefault |= material == defaultMaterial;
            std::vector<TriangleIndices> triangles = triangulatePolygon(points);
            if (triangles.empty()) {
                ++dropped;
                continue;
            }
            for (const TriangleIndices& t : triangles) {
                Triangle tri;
                for (std::size_t k = 0; k < 3; ++k) {
                    tri.vertex[k] = points[t[k]];
                    if (smooth) tri.normal[k] = normals[t[k]];
                }
                // A sliver of a polygon can still be degenerate on its own.
                if (glm::length(glm::cross(tri.vertex[1] - tri.vertex[0], tri.vertex[2] - tri.vertex[0])) == 0.0) {
                    ++dropped;
                    continue;
                }
                tri.smooth = smooth;
                tri.material = material;
                scene.triangles.push_back(tri);
            }
        }
    }
    if (usedDefault) {
        Material m;
        m.name = "default";
        m.ka = 0.1;
        m.kd = 0.7;
        m.ks = 0.2;
        m.shininess = 32.0;
        m.diffuse = Vec3(0.8);
        scene.materials.push_back(m);
    }
    if (scene.triangles.empty()) throw SceneError(path + ": the OBJ file has no faces with area");
    if (dropped > 0) scene.notes.push_back(path + ": dropped " + std::to_string(dropped) + " zero-area face(s)");
    return scene;
}

void frameMeshScene(Scene& scene) {
    Aabb box;
    for (const Triangle& t : scene.triangles) box.grow(boundsOf(t));
    for (const Sphere& s : scene.spheres) box.grow(boundsOf(s));
    const Vec3 centre = box.centre();
    const double radius = std::max(1e-6, 0.5 * glm::length(box.extent()));
    scene.camera.fov = 40.0;
    scene.camera.at = centre;
    scene.camera.up = Vec3(0.0, 1.0, 0.0);
    const Vec3 direction = glm::normalize(Vec3(0.35, 0.3, 1.0));
    const double distance = 1.1 * radius / std::sin(scene.camera.fov * std::numbers::pi / 360.0);
    scene.camera.from = centre + distance * direction;
    PointLight light;
    light.position = centre + distance * glm::normalize(Vec3(-0.5, 1.0, 0.8));
    light.intensity = Vec3(1.0);
    scene.pointLights.push_back(light);
    scene.ambient = Vec3(0.2);
    scene.background = Vec3(0.05, 0.05, 0.08);
    scene.width = 640;
    scene.height = 480;
}

}  // namespace eclair
