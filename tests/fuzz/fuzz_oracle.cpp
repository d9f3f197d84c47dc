#include "fuzz_oracle.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "bvh_invariants.h"
#include "cpu/cpu_renderer.h"
#include "scene/bounded_primitives.h"
#include "scene/errors.h"

namespace eclair::fuzz {
namespace {

[[noreturn]] void defect(const std::string& what) {
    std::fprintf(stderr, "fuzz oracle: %s\n", what.c_str());
    std::fflush(stderr);
    std::abort();
}

bool environmentSays(const char* name) {
    const char* value = std::getenv(name);
    return value && std::string(value) == "1";
}

// ECLAIR_FUZZ_VERBOSE=1: one line per input saying whether it was accepted, or why not (to see
// what a corpus reaches).
void tell(const std::string& verdict) {
    static const bool verbose = environmentSays("ECLAIR_FUZZ_VERBOSE");
    if (verbose) std::fprintf(stderr, "fuzz input: %s\n", verdict.c_str());
}

}  // namespace

const char* scenesFolder() { return ECLAIR_SOURCE_DIR "/scenes"; }

void checkAcceptedScene(const Scene& loaded) {
    const std::vector<Aabb> boxes = boundsOf(loaded, boundedPrimitives(loaded));
    const BvhSettings settings;
    const Bvh bvh = buildBvh(boxes, settings);
    if (std::string problem = test::bvhProblem(bvh, boxes, settings.maxLeafSize); !problem.empty()) {
        defect("BVH invariant broken: " + problem);
    }

    Scene scene = loaded;
    scene.width = 4;
    scene.height = 4;
    scene.render.maxDepth = std::min(scene.render.maxDepth, 2);
    scene.render.aa = Antialiasing{};
    const RenderResult result = CpuRenderer(scene, 1).render();
    for (std::size_t i = 0; i < result.image.pixels.size(); ++i) {
        const glm::vec3& p = result.image.pixels[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            defect("pixel " + std::to_string(i) + " of the 4x4 CPU render is not finite (" + std::to_string(p.x) + ", " +
                   std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
        }
    }
}

int runTarget(const std::uint8_t* data, std::size_t size, const std::function<Scene(std::string_view)>& load) {
    Scene scene;
    try {
        scene = load(std::string_view(reinterpret_cast<const char*>(data), size));
    } catch (const SceneError& e) {
        tell(std::string("rejected: ") + e.what());
        return 0;
    } catch (const UnsupportedError& e) {
        tell(std::string("unsupported: ") + e.what());
        return 0;
    } catch (const std::exception& e) {
        defect(std::string("the reader threw something other than SceneError: ") + e.what());
    }
    tell("accepted");
    try {
        checkAcceptedScene(scene);
    } catch (const UnsupportedError& e) {
        tell(std::string("unsupported at render: ") + e.what());
        return 0;  // e.g. more primitives than a BVH reference addresses
    } catch (const std::exception& e) {
        defect(std::string("an accepted scene failed to render: ") + e.what());
    }
    return 0;
}

}  // namespace eclair::fuzz
