#include "io/obj_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include <glm/geometric.hpp>

#include "io/decimal_number.h"
#include "io/mtl_reader.h"
#include "io/text_file.h"
#include "scene/aabb.h"
#include "scene/errors.h"
#include "scene/polygon_triangulation.h"
#include "scene/scene_validation.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

// Triangles of faces without a usable material until the default material's index is known.
constexpr std::uint32_t kDefaultMaterial = std::numeric_limits<std::uint32_t>::max();

// The .mtl next to the OBJ; files made on case-insensitive systems often differ in case only.
fs::path findMtl(const fs::path& directory, const std::string& name) {
    const fs::path folder = directory.empty() ? fs::path(".") : directory;
    std::error_code ec;
    if (fs::path exact = directory / name; fs::exists(exact, ec)) return exact;
    auto lower = [](std::string s) {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        return s;
    };
    const std::string wanted = lower(name);
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        if (lower(entry.path().filename().string()) == wanted) return entry.path();
    }
    throw SceneError("material file \"" + name + "\" not found in " + folder.string());
}

// The OBJ's state while its lines are read: what has been defined so far.
class ObjParser {
public:
    ObjParser(const std::string& source, const MtlLibraryReader& readMtl) : source_(source), readMtl_(readMtl) {
        scene_.sourcePath = source;
    }

    void line(std::string_view text, int lineNumber) {
        lineNumber_ = lineNumber;
        if (readPlainVector(text)) return;
        if (auto hash = text.find('#'); hash != std::string_view::npos) text = text.substr(0, hash);
        splitWords(text, words_);
        const std::vector<std::string_view>& w = words_;
        if (w.empty()) return;
        if (w[0] == "v" || w[0] == "vn") {
            // "v x y z [w]" and "vn x y z": only x, y, z are used, every number is checked.
            if (w.size() < 4) fail(std::string(w[0]) + " needs 3 numbers");
            Vec3 p;
            for (std::size_t i = 1; i < w.size(); ++i) {
                const double v = number(w[i]);
                if (i <= 3) p[int(i - 1)] = v;
            }
            (w[0] == "v" ? positions_ : normals_).push_back(p);
        } else if (w[0] == "vt") {
            if (w.size() < 2) fail("vt needs 1 number");
            for (std::size_t i = 1; i < w.size(); ++i) number(w[i]);
            ++texcoords_;
        } else if (w[0] == "f") {
            face(w);
        } else if (w[0] == "usemtl") {
            const std::string name(trimmed(text.substr(text.find("usemtl") + 6)));
            auto it = materialNames_.find(name);
            material_ = it == materialNames_.end() ? kDefaultMaterial : it->second;
        } else if (w[0] == "mtllib") {
            // A file name may contain spaces: the rest of the line.
            const std::string name(trimmed(text.substr(text.find("mtllib") + 6)));
            if (name.empty()) fail("mtllib names no file");
            if (!mtllibs_.insert(name).second) return;
            std::vector<Material> materials;
            try {
                const MtlLibrary library = readMtl_(name);
                materials = parseMtl(library.text, library.source);
            } catch (const SceneError& e) {
                fail(std::string("mtllib: ") + e.what());
            }
            for (Material& m : materials) {
                // The first definition of a name is the one usemtl finds.
                materialNames_.try_emplace(m.name, static_cast<std::uint32_t>(scene_.materials.size()));
                scene_.materials.push_back(std::move(m));
            }
        }
        // o, g, s, l, p and the rest name groups or non-face elements: nothing to render.
    }

    Scene finish() {
        const auto defaultIndex = static_cast<std::uint32_t>(scene_.materials.size());
        bool usedDefault = false;
        for (Triangle& t : scene_.triangles) {
            if (t.material != kDefaultMaterial) continue;
            t.material = defaultIndex;
            usedDefault = true;
        }
        if (usedDefault) {
            Material m;
            m.name = "default";
            m.ka = 0.1;
            m.kd = 0.7;
            m.ks = 0.2;
            m.shininess = 32.0;
            m.diffuse = Vec3(0.8);
            scene_.materials.push_back(m);
        }
        if (scene_.triangles.empty()) throw SceneError(source_ + ": the OBJ file has no faces with area");
        if (dropped_ > 0) scene_.notes.push_back(source_ + ": dropped " + std::to_string(dropped_) + " zero-area face(s)");
        return std::move(scene_);
    }

private:
    // "v x y z" or "vn x y z", three short decimals in range and nothing else: the bulk of a mesh,
    // read in one pass over the line. False for anything else (a fourth number, a comment, a long
    // or bad number), which the general way then reads, with the same result or error.
    bool readPlainVector(std::string_view text) {
        const bool normal = text.size() > 2 && text[0] == 'v' && text[1] == 'n';
        const std::size_t start = normal ? 2 : 1;
        if (text.size() <= start || text[0] != 'v' || !isWordSpace(text[start])) return false;
        const char* p = text.data() + start;
        const char* const end = text.data() + text.size();
        Vec3 v;
        for (int k = 0; k < 3; ++k) {
            while (p != end && isWordSpace(*p)) ++p;
            double x = 0.0;
            const char* const stop = readShortDecimal(p, end, x);
            if (stop == nullptr || (stop != end && !isWordSpace(*stop)) || !(std::abs(x) <= kMaxCoordinate)) return false;
            v[k] = x;
            p = stop;
        }
        while (p != end && isWordSpace(*p)) ++p;
        if (p != end) return false;
        (normal ? normals_ : positions_).push_back(v);
        return true;
    }

    [[noreturn]] void fail(const std::string& message) const {
        throw SceneError(source_ + ":" + std::to_string(lineNumber_) + ": " + message);
    }

    double number(std::string_view w) const {
        double v = 0.0;
        if (!parseNumber(w, v)) fail("expected a number, got \"" + std::string(w) + "\"");
        if (!std::isfinite(v)) fail("not a finite number: \"" + std::string(w) + "\"");
        if (!(std::abs(v) <= kMaxCoordinate)) {
            fail("\"" + std::string(w) + "\" is out of range (coordinates must be within +-" + formatNumber(kMaxCoordinate) + ")");
        }
        return v;
    }

    // A 1-based index, or a negative one counting back from the last defined, into `count`
    // elements defined so far; returns it 0-based.
    std::size_t index(std::string_view w, std::size_t count, const char* kind) const {
        long long value = 0;
        auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
        if (ec != std::errc() || end != w.data() + w.size() || value == 0) {
            fail(std::string("bad ") + kind + " index \"" + std::string(w) + "\"");
        }
        const long long n = static_cast<long long>(count);
        const long long resolved = value > 0 ? value : n + value + 1;
        if (resolved < 1 || resolved > n) {
            fail(std::string("face refers to ") + kind + " " + std::to_string(value) + " but " + std::to_string(count) +
                 " are defined so far");
        }
        return static_cast<std::size_t>(resolved - 1);
    }

    // "f v v v ...", each corner "v", "v/vt", "v//vn" or "v/vt/vn".
    void face(const std::vector<std::string_view>& w) {
        const std::size_t corners = w.size() - 1;
        if (corners < 3) fail("a face needs at least 3 vertices, got " + std::to_string(corners));
        if (corners > kMaxFaceVertices) {
            fail("a face of " + std::to_string(corners) + " vertices is more than the limit of " +
                 std::to_string(kMaxFaceVertices));
        }
        points_.clear();
        faceNormals_.clear();
        bool smooth = true;
        for (std::size_t i = 1; i < w.size(); ++i) {
            const std::string_view corner = w[i];
            const std::size_t s1 = corner.find('/');
            points_.push_back(positions_[index(corner.substr(0, s1), positions_.size(), "vertex")]);
            std::size_t s2 = std::string_view::npos;
            if (s1 != std::string_view::npos) {
                s2 = corner.find('/', s1 + 1);
                const std::string_view vt = corner.substr(s1 + 1, s2 == std::string_view::npos ? s2 : s2 - s1 - 1);
                if (!vt.empty()) index(vt, texcoords_, "texture coordinate");
            }
            if (s2 == std::string_view::npos) {
                smooth = false;
                continue;
            }
            const Vec3 n = normals_[index(corner.substr(s2 + 1), normals_.size(), "normal")];
            const double length = glm::length(n);
            if (!(length > 0.0)) smooth = false;
            faceNormals_.push_back(length > 0.0 ? n / length : n);
        }
        const std::vector<TriangleIndices> triangles = triangulatePolygon(points_);
        if (triangles.empty()) {
            ++dropped_;
            return;
        }
        if (scene_.triangles.size() + triangles.size() > kMaxScenePrimitives) {
            fail("the file holds more than the limit of " + std::to_string(kMaxScenePrimitives) + " primitives");
        }
        for (const TriangleIndices& t : triangles) {
            Triangle tri;
            for (std::size_t k = 0; k < 3; ++k) {
                tri.vertex[k] = points_[t[k]];
                if (smooth) tri.normal[k] = faceNormals_[t[k]];
            }
            // A sliver of a polygon can still be degenerate on its own.
            if (glm::length(glm::cross(tri.vertex[1] - tri.vertex[0], tri.vertex[2] - tri.vertex[0])) == 0.0) {
                ++dropped_;
                continue;
            }
            tri.smooth = smooth;
            tri.material = material_;
            scene_.triangles.push_back(tri);
        }
    }

    const std::string& source_;
    const MtlLibraryReader& readMtl_;
    Scene scene_;
    int lineNumber_ = 0;
    std::vector<Vec3> positions_, normals_;
    std::size_t texcoords_ = 0;
    std::map<std::string, std::uint32_t> materialNames_;
    std::set<std::string> mtllibs_;  // each library is read once
    std::uint32_t material_ = kDefaultMaterial;
    std::size_t dropped_ = 0;
    std::vector<Vec3> points_, faceNormals_;  // the current face's corners
    std::vector<std::string_view> words_;     // the current line's words
};


}  // namespace

Scene parseObj(std::string_view text, const std::string& sourceName, const MtlLibraryReader& readMtl) {
    ObjParser parser(sourceName, readMtl);
    forEachLine(text, [&](std::string_view line, int number) { parser.line(line, number); });
    return parser.finish();
}

Scene readObj(const std::string& path, ReadBudget& budget) {
    const std::string text = readTextFile(path, "OBJ file", &budget);
    const fs::path directory = fs::path(path).parent_path();
    return parseObj(text, path, [&](const std::string& name) {
        const fs::path mtl = findMtl(directory, name);
        return MtlLibrary{mtl.string(), readTextFile(mtl.string(), "material file", &budget)};
    });
}

Scene readObj(const std::string& path) {
    ReadBudget budget;
    return readObj(path, budget);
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
