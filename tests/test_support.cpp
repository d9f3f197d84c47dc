#include "test_support.h"

#include <cstdlib>
#include <memory>

#include "cpu/cpu_renderer.h"
#include "io/scene_loader.h"
#include "scene/scene_overrides.h"
#include "vulkan/gpu_renderer.h"

namespace eclair::test {
namespace {

struct SharedContext {
    std::unique_ptr<VulkanContext> context;
    std::string reason;
};

SharedContext& shared() {
    static SharedContext s = [] {
        SharedContext out;
        const char* device = std::getenv("ECLAIR_TEST_DEVICE");
        try {
            out.context = std::make_unique<VulkanContext>(
                ContextOptions{.device = device ? device : "llvmpipe", .validation = true});
        } catch (const std::exception& e) {
            out.reason = e.what();
        }
        return out;
    }();
    return s;
}

}  // namespace

VulkanContext* vulkanContext() { return shared().context.get(); }
std::string vulkanUnavailableReason() { return shared().reason; }

bool vulkanRequired() {
    const char* v = std::getenv("ECLAIR_REQUIRE_VULKAN");
    return v && std::string(v) == "1";
}

RenderResult renderWith(Backend backend, const Scene& scene) {
    if (backend == Backend::Cpu) return CpuRenderer(scene).render();
    VulkanContext* context = vulkanContext();
    if (!context) throw std::runtime_error("no Vulkan device: " + vulkanUnavailableReason());
    RenderResult r = GpuRenderer(*context).render(scene);
    for (const std::string& m : context->takeValidationMessages()) ADD_FAILURE() << m;
    return r;
}

Scene sceneFromJson(const std::string& json) { return parseSceneJson(json, "<inline scene>"); }

std::string sourcePath(const std::string& relative) {
    return std::string(ECLAIR_SOURCE_DIR) + "/" + relative;
}

const char* backendName(Backend backend) { return backend == Backend::Cpu ? "Cpu" : "Vulkan"; }

Material blankMaterial(const std::string& name) {
    Material m;
    m.name = name;
    m.ka = m.kd = m.ks = 0.0;
    m.shininess = 1.0;
    m.diffuse = m.specular = Vec3(1.0);
    return m;
}

std::uint32_t addMaterial(Scene& s, Material m) {
    s.materials.push_back(std::move(m));
    return static_cast<std::uint32_t>(s.materials.size() - 1);
}

long differingPixels(const Image& tested, const Image& reference) {
    long count = 0;
    for (int y = 0; y < reference.height; ++y) {
        for (int x = 0; x < reference.width; ++x) count += tested.at(x, y) != reference.at(x, y) ? 1 : 0;
    }
    return count;
}

Scene sized(Scene s, int width, int height) {
    SceneOverrides o;
    o.width = width;
    o.height = height;
    return withOverrides(std::move(s), o);
}

Scene onePixelScene(const Vec3& from, const Vec3& at, const Vec3& up) {
    Scene s;
    s.width = s.height = 1;
    s.camera.from = from;
    s.camera.at = at;
    s.camera.up = up;
    return s;
}

}  // namespace eclair::test
