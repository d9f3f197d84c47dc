#include "io/nff_reader.h"

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "io/text_file.h"
#include "render_limits.h"
#include "scene/errors.h"
#include "scene/polygon_triangulation.h"
#include "scene/scene_validation.h"

namespace eclair {
namespace {

// Whitespace-separated tokens with their line numbers; `#` comments run to the end of a line.
class Tokens {
public:
    Tokens(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

    bool atEnd() {
        skipSpace();
        return pos_ >= text_.size();
    }
    int line() const { return line_; }

    std::string_view word(const char* what) {
        skipSpace();
        if (pos_ >= text_.size()) {
            // Name the line of the last token: where the truncated directive is.
            failAt(lastTokenLine_, "unexpected end of file, expected " + std::string(what));
        }
        std::size_t start = pos_;
        while (pos_ < text_.size() && !isSpace(text_[pos_]) && text_[pos_] != '#') ++pos_;
        tokenLine_ = lastTokenLine_ = line_;
        return text_.substr(start, pos_ - start);
    }

    void expect(std::string_view keyword) {
        std::string_view w = word(std::string(keyword).c_str());
        if (w != keyword) fail("expected \"" + std::string(keyword) + "\", got \"" + std::string(w) + "\"");
    }

    double number(const char* what) {
        std::string_view w = word(what);
        double value = 0.0;
        if (!parseNumber(w, value)) {
            fail("expected " + std::string(what) + ", got \"" + std::string(w) + "\"");
        }
        if (!std::isfinite(value)) fail(std::string(what) + " is not a finite number: \"" + std::string(w) + "\"");
        return value;
    }

    int integer(const char* what) {
        double v = number(what);
        if (v != std::floor(v) || std::abs(v) > 1e9) {
            fail(std::string(what) + " must be an integer in [-1000000000, 1000000000]");
        }
        return static_cast<int>(v);
    }

    Vec3 vec3(const char* what) {
        Vec3 v;
        v.x = number(what);
        v.y = number(what);
        v.z = number(what);
        return v;
    }

    // An error about the last token read.
    [[noreturn]] void fail(const std::string& message) const {
        throw SceneError(source_ + ":" + std::to_string(tokenLine_) + ": " + message);
    }
    [[noreturn]] void failAt(int line, const std::string& message) const {
        throw SceneError(source_ + ":" + std::to_string(line) + ": " + message);
    }

private:
    static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
    void skipSpace() {
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            if (c == '\n') {
                ++line_;
                ++pos_;
            } else if (isSpace(c)) {
                ++pos_;
            } else if (c == '#') {
                while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
            } else {
                break;
            }
        }
        tokenLine_ = line_;
    }

    std::string_view text_;
    std::string source_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int tokenLine_ = 1;
    int lastTokenLine_ = 1;
};

struct NffReader {
    Tokens& in;
    Scene& scene;
    bool haveView = false;
    bool haveMaterial = false;
    std::vector<int> lightLines;  // lights are scaled to 1/sqrt(N) at the end

    // Fails on the model's rule for the item just read (scene/scene_validation.h), naming the
    // directive: "s: radius: must be in [1e-06, 1e+06] (got 1e+19)".
    void require(const char* directive, const SceneProblem& problem) {
        if (problem) in.fail(std::string(directive) + ": " + (problem.key.empty() ? problem.problem : problem.message()));
    }

    // Refuses the primitives past kMaxScenePrimitives before they are stored.
    void makeRoom(std::size_t more) {
        if (primitiveCount(scene) + more > kMaxScenePrimitives) {
            in.fail("the file holds more than the limit of " + std::to_string(kMaxScenePrimitives) + " primitives");
        }
    }

    void readView() {
        int line = in.line();
        in.expect("from");
        scene.camera.from = in.vec3("from coordinate");
        in.expect("at");
        scene.camera.at = in.vec3("at coordinate");
        in.expect("up");
        scene.camera.up = in.vec3("up coordinate");
        in.expect("angle");
        scene.camera.fov = in.number("angle");
        if (!(scene.camera.fov > 0.0 && scene.camera.fov < 180.0)) in.fail("angle must be in (0, 180) degrees");
        in.expect("hither");
        if (in.number("hither") < 0.0) in.fail("hither must not be negative");
        in.expect("resolution");
        scene.width = in.integer("x resolution");
        scene.height = in.integer("y resolution");
        if (scene.width < 1 || scene.width > gpu::kMaxImageSide || scene.height < 1 || scene.height > gpu::kMaxImageSide) {
            in.fail("resolution must be in [1, " + std::to_string(gpu::kMaxImageSide) + "]");
        }
        Vec3 view = scene.camera.at - scene.camera.from;
        if (glm::length(view) == 0.0) in.failAt(line, "view: at equals from");
        if (glm::length(scene.camera.up) == 0.0 ||
            glm::length(glm::cross(glm::normalize(view), glm::normalize(scene.camera.up))) < 1e-9) {
            in.failAt(line, "view: up is zero or parallel to the viewing direction");
        }
        if (SceneProblem p = cameraProblem(scene.camera)) in.failAt(line, "view: " + p.message());
        haveView = true;
    }

    void readLight() {
        lightLines.push_back(in.line());
        PointLight light;
        light.position = in.vec3("light position");
        light.intensity = Vec3(1.0);
        // An optional colour: three more numbers on the same line.
        int line = in.line();
        if (peekNumberOnLine(line)) {
            light.intensity = in.vec3("light colour");
            if (light.intensity.x < 0 || light.intensity.y < 0 || light.intensity.z < 0) {
                in.fail("light colour must not be negative");
            }
        }
        require("l", pointLightProblem(light));
        scene.pointLights.push_back(light);
    }

    // True when the next token is a number on `line` (NFF's optional fields).
    bool peekNumberOnLine(int line) {
        Tokens probe = in;
        if (probe.atEnd() || probe.line() != line) return false;
        double v;
        return parseNumber(probe.word("number"), v);
    }

    void readMaterial() {
        Material m;
        m.name = "nff" + std::to_string(scene.materials.size());
        m.diffuse = in.vec3("colour");
        m.kd = in.number("Kd");
        double ks = in.number("Ks");
        m.shininess = in.number("Shine");
        m.kt = in.number("T");
        m.ior = in.number("index of refraction");
        if (m.diffuse.x < 0 || m.diffuse.y < 0 || m.diffuse.z < 0) in.fail("colour must not be negative");
        if (m.kd < 0.0) in.fail("Kd must not be negative");
        if (ks < 0.0 || ks > 1.0) in.fail("Ks must be in [0, 1]");
        if (m.shininess < 0.0) in.fail("Shine must not be negative");
        if (m.kt < 0.0 || m.kt > 1.0) in.fail("T must be in [0, 1]");
        if (m.kt > 0.0 && !(m.ior > 0.0)) in.fail("index of refraction must be positive when T > 0");
        if (!(m.ior > 0.0)) m.ior = 1.0;  // opaque SPD materials carry 0
        m.ks = ks;
        m.kr = ks;
        m.ka = 0.0;
        m.specular = Vec3(1.0);
        require("f", materialProblem(m));
        scene.materials.push_back(m);
        haveMaterial = true;
    }

    std::uint32_t currentMaterial(const char* directive) {
        if (!haveView) in.fail(std::string("\"") + directive + "\" before the view (\"v\")");
        if (!haveMaterial) in.fail(std::string("\"") + directive + "\" before any material (\"f\")");
        return static_cast<std::uint32_t>(scene.materials.size() - 1);
    }

    void readSphere() {
        std::uint32_t material = currentMaterial("s");
        Sphere s;
        s.center = in.vec3("sphere centre");
        s.radius = in.number("sphere radius");
        if (s.radius < 0.0) in.fail("negative sphere radius (NFF's inside-only spheres) is not supported");
        if (s.radius == 0.0) in.fail("sphere radius must be positive");
        require("s", sphereProblem(s));
        makeRoom(1);
        s.material = material;
        scene.spheres.push_back(s);
    }

    void readCone() {
        std::uint32_t material = currentMaterial("c");
        Cone c;
        c.base = in.vec3("cone base");
        c.baseRadius = in.number("cone base radius");
        c.apex = in.vec3("cone apex");
        c.apexRadius = in.number("cone apex radius");
        if (c.baseRadius < 0.0 || c.apexRadius < 0.0) {
            in.fail("negative cone radius (NFF's inside-only cones) is not supported");
        }
        if (c.baseRadius == 0.0 && c.apexRadius == 0.0) in.fail("cone has two zero radii");
        if (glm::length(c.apex - c.base) == 0.0) in.fail("cone base and apex coincide");
        require("c", coneProblem(c));
        makeRoom(1);
        c.material = material;
        scene.cones.push_back(c);
    }

    void readPolygon(bool patch) {
        const char* directive = patch ? "pp" : "p";
        int line = in.line();
        std::uint32_t material = currentMaterial(directive);
        int count = in.integer("vertex count");
        if (count < 3) in.fail(std::string(directive) + ": a polygon needs at least 3 vertices, got " + std::to_string(count));
        if (std::size_t(count) > kMaxPolygonVertices) {
            in.fail(std::string(directive) + ": a polygon of " + std::to_string(count) + " vertices is more than the limit of " +
                    std::to_string(kMaxPolygonVertices));
        }
        std::vector<Vec3> points, normals;
        points.reserve(static_cast<std::size_t>(count));
        for (int i = 0; i < count; ++i) {
            points.push_back(in.vec3("vertex coordinate"));
            require(directive, coordinateProblem(points.back()));
            if (patch) {
                Vec3 n = in.vec3("vertex normal");
                if (glm::length(n) == 0.0) in.fail("pp: zero vertex normal");
                normals.push_back(glm::normalize(n));
            }
        }
        std::vector<TriangleIndices> triangles = triangulatePolygon(points);
        if (triangles.empty()) {
            in.failAt(line, std::string(directive) + ": degenerate polygon (zero area)");
        }
        makeRoom(triangles.size());
        for (const TriangleIndices& t : triangles) {
            Triangle tri;
            for (int k = 0; k < 3; ++k) {
                tri.vertex[static_cast<std::size_t>(k)] = points[t[static_cast<std::size_t>(k)]];
                if (patch) tri.normal[static_cast<std::size_t>(k)] = normals[t[static_cast<std::size_t>(k)]];
            }
            tri.smooth = patch;
            tri.material = material;
            scene.triangles.push_back(tri);
        }
    }

    void read() {
        while (!in.atEnd()) {
            std::string_view directive = in.word("a directive");
            if (directive == "v") readView();
            else if (directive == "b") {
                scene.background = in.vec3("background colour");
                if (scene.background.x < 0 || scene.background.y < 0 || scene.background.z < 0) {
                    in.fail("background colour must not be negative");
                }
                require("b", colourProblem(scene.background));
            } else if (directive == "l") readLight();
            else if (directive == "f") readMaterial();
            else if (directive == "s") readSphere();
            else if (directive == "c") readCone();
            else if (directive == "p") readPolygon(false);
            else if (directive == "pp") readPolygon(true);
            else in.fail("unknown NFF directive \"" + std::string(directive) + "\"");
        }
        if (!haveView) throw SceneError(scene.sourcePath + ": no view (\"v\") in the file");
        if (!scene.pointLights.empty()) {
            double share = 1.0 / std::sqrt(double(scene.pointLights.size()));
            for (PointLight& l : scene.pointLights) l.intensity *= share;
        }
    }
};

}  // namespace

Scene parseNff(std::string_view text, const std::string& sourceName) {
    Scene scene;
    scene.sourcePath = sourceName;
    scene.ambient = Vec3(0.0);
    scene.background = Vec3(0.0);
    scene.render.maxDepth = 4;
    scene.render.minWeight = 0.0;
    scene.transfer = Transfer::Linear;  // SPD's colours are display values, written without a transfer
    Tokens tokens(text, sourceName);
    NffReader{tokens, scene}.read();
    return scene;
}

}  // namespace eclair
