// render_layers_test.cpp — `render --aov`: the term layers add up to the image, each equals a
// render with only its term on, and the first-hit layers hold what the ray tree saw.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/render_layer_files.h"
#include "binary_runner.h"
#include "cpu/cpu_renderer.h"
#include "io/image_io.h"
#include "io/image_reader.h"
#include "io/scene_loader.h"
#include "scene/errors.h"
#include "test_support.h"
#include "vulkan/gpu_layers.h"

namespace eclair {
namespace {

const std::vector<RenderLayer> kTerms = {RenderLayer::Ambient,    RenderLayer::Diffuse,    RenderLayer::Specular,
                                         RenderLayer::Reflection, RenderLayer::Refraction, RenderLayer::Background};

Scene featureScene(const std::string& name, AaMode mode = AaMode::None) {
    Scene scene = loadScene(test::sourcePath("scenes/" + name));
    scene.width = 48;
    scene.height = 36;
    scene.render.aa.mode = mode;
    scene.render.aa.spp = 4;
    return scene;
}

RenderResult cpuRender(const Scene& scene, const std::vector<RenderLayer>& layers = {}) {
    return CpuRenderer(scene, 2).render({}, layers);
}

glm::vec3 pixelOf(const LayerValues& layer, std::size_t i) {
    return {layer.values[3 * i], layer.values[3 * i + 1], layer.values[3 * i + 2]};
}

// Largest channel difference between an image and a sum of term layers, over every pixel.
double largestDifference(const Image& image, const std::vector<const LayerValues*>& layers) {
    double largest = 0.0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        glm::dvec3 sum(0.0);
        for (const LayerValues* layer : layers) sum += glm::dvec3(pixelOf(*layer, i));
        for (int k = 0; k < 3; ++k) largest = std::max(largest, std::abs(sum[k] - double(image.pixels[i][k])));
    }
    return largest;
}

std::vector<const LayerValues*> all(const RenderResult& r) {
    std::vector<const LayerValues*> out;
    for (const LayerValues& l : r.layers) out.push_back(&l);
    return out;
}

TEST(RenderLayers, TermsOfEverySampleSumToItsRadianceInDouble) {
    for (const char* name : {"showcase.json", "features/refraction.json", "features/fresnel.json",
                             "features/area_light.json", "features/total_internal_reflection.json"}) {
        const Scene scene = featureScene(name);
        const CpuRenderer reference(scene, 1);
        double largest = 0.0;
        for (int y = 0; y < scene.height; ++y) {
            for (int x = 0; x < scene.width; ++x) {
                SampleTerms terms;
                const Vec3 c = reference.traceTerms(x + 0.5, y + 0.5, terms);
                Vec3 sum(0.0);
                for (const Vec3& t : terms.term) sum += t;
                for (int k = 0; k < 3; ++k) largest = std::max(largest, std::abs(sum[k] - c[k]));
            }
        }
        EXPECT_LE(largest, 1e-9) << name;
    }
}

TEST(RenderLayers, TermLayersSumToTheImageInEveryAntialiasingMode) {
    for (AaMode mode : {AaMode::None, AaMode::Uniform, AaMode::Adaptive}) {
        Scene scene = featureScene("showcase.json", mode);
        // Lights four times as bright: many samples are clamped to 1 before they are averaged.
        for (PointLight& l : scene.pointLights) l.intensity *= 4.0;
        for (AreaLight& l : scene.areaLights) l.intensity *= 4.0;
        const RenderResult r = cpuRender(scene, kTerms);
        ASSERT_EQ(r.layers.size(), kTerms.size());
        EXPECT_EQ(r.image.pixels, cpuRender(scene).image.pixels) << "layers do not change the image";
        // Six floats rounded from doubles: a few float ulps of a value up to 1.
        EXPECT_LE(largestDifference(r.image, all(r)), 1e-6) << int(mode);
        std::size_t clamped = 0;
        for (const glm::vec3& p : cpuRender(scene).image.pixels) clamped += std::max({p.x, p.y, p.z}) >= 1.0f;
        EXPECT_GT(clamped, 20u) << "the test needs clamped pixels";
    }
}

// The scene with every material changed by `change` and the ray tree cut at the camera node.
Scene onlyLocal(Scene scene, void (*change)(Material&)) {
    scene.render.maxDepth = 0;
    scene.background = Vec3(0.0);
    for (Material& m : scene.materials) change(m);
    return scene;
}

TEST(RenderLayers, EachTermLayerEqualsARenderWithOnlyThatTerm) {
    const Scene scene = featureScene("showcase.json");
    const RenderResult r = cpuRender(scene, kTerms);
    auto layer = [&](RenderLayer l) { return &r.layers[std::size_t(l)]; };

    Scene ambientOnly = onlyLocal(scene, [](Material&) {});
    ambientOnly.pointLights.clear();
    ambientOnly.areaLights.clear();
    EXPECT_LE(largestDifference(cpuRender(ambientOnly).image, {layer(RenderLayer::Ambient)}), 1e-6);

    const Scene diffuseOnly = onlyLocal(scene, [](Material& m) { m.ka = m.ks = 0.0; m.fresnel = false; });
    EXPECT_LE(largestDifference(cpuRender(diffuseOnly).image, {layer(RenderLayer::Diffuse)}), 1e-6);

    const Scene specularOnly = onlyLocal(scene, [](Material& m) { m.ka = m.kd = 0.0; });
    EXPECT_LE(largestDifference(cpuRender(specularOnly).image, {layer(RenderLayer::Specular)}), 1e-6);

    Scene backgroundOnly = onlyLocal(scene, [](Material& m) { m.ka = m.kd = m.ks = 0.0; m.fresnel = false; });
    backgroundOnly.background = scene.background;
    EXPECT_LE(largestDifference(cpuRender(backgroundOnly).image, {layer(RenderLayer::Background)}), 1e-6);
}

// What the children brought is the full image less the image of the camera nodes alone.
TEST(RenderLayers, ReflectionAndRefractionAreWhatTheChildRaysAdd) {
    for (const char* name : {"features/reflection.json", "features/refraction.json", "showcase.json"}) {
        const Scene scene = featureScene(name);
        const RenderResult r = cpuRender(scene, {RenderLayer::Reflection, RenderLayer::Refraction});
        Scene depthZero = scene;
        depthZero.render.maxDepth = 0;
        const Image local = cpuRender(depthZero).image;
        Image children(scene.width, scene.height);
        for (std::size_t i = 0; i < children.pixels.size(); ++i) children.pixels[i] = r.image.pixels[i] - local.pixels[i];
        EXPECT_LE(largestDifference(children, all(r)), 2e-6) << name;
    }
    // No transparent material: nothing is refracted.
    const RenderResult mirrors = cpuRender(featureScene("features/reflection.json"), {RenderLayer::Refraction});
    for (float v : mirrors.layers[0].values) ASSERT_EQ(v, 0.0f);
}

TEST(RenderLayers, DepthNormalAlbedoAreTheFirstHitsAndSamplesTheCount) {
    const Scene scene = featureScene("features/reflection.json");
    const RenderResult r =
        cpuRender(scene, {RenderLayer::Depth, RenderLayer::Normal, RenderLayer::Albedo, RenderLayer::Samples});
    const CpuRenderer reference(scene, 1);
    int hits = 0;
    for (int y = 0; y < scene.height; y += 5) {
        for (int x = 0; x < scene.width; x += 5) {
            const std::size_t i = std::size_t(y) * std::size_t(scene.width) + std::size_t(x);
            const RayNode root = reference.explainSample(x, y, -1).root;
            EXPECT_EQ(r.layers[3].values[i], 1.0f);
            if (!root.hit) {
                EXPECT_EQ(r.layers[0].values[i], 0.0f);
                continue;
            }
            ++hits;
            EXPECT_EQ(r.layers[0].values[i], float(root.distance));
            EXPECT_EQ(pixelOf(r.layers[1], i), glm::vec3(root.normal));
            const Material& m = *std::find_if(scene.materials.begin(), scene.materials.end(),
                                              [&](const Material& mm) { return mm.name == root.material; });
            EXPECT_EQ(pixelOf(r.layers[2], i), glm::vec3(m.diffuse));
        }
    }
    EXPECT_GT(hits, 20);
    const RenderResult uniform = cpuRender(featureScene("features/reflection.json", AaMode::Uniform), {RenderLayer::Samples});
    for (float v : uniform.layers[0].values) ASSERT_EQ(v, 4.0f);
}

TEST(RenderLayers, NamesParseAndBadNamesAreRefused) {
    EXPECT_EQ(parseRenderLayers("depth,ambient"), (std::vector<RenderLayer>{RenderLayer::Depth, RenderLayer::Ambient}));
    EXPECT_THROW(parseRenderLayers("ambiant"), SceneError);
    EXPECT_THROW(parseRenderLayers("depth,depth"), SceneError);
    EXPECT_THROW(parseRenderLayers(""), SceneError);
    EXPECT_EQ(layerPath("out/a.png", RenderLayer::Normal), "out/a.normal.png");
    EXPECT_EQ(layerPath("b.pfm", RenderLayer::Depth), "b.depth.pfm");
}

}  // namespace
}  // namespace eclair

namespace eclair {
namespace {

class RenderLayersCommand : public test::ScratchFolderTest {};

TEST_F(RenderLayersCommand, AovWritesOneFilePerLayerBesideTheImage) {
    const std::string scene = test::sourcePath("scenes/features/reflection.json");
    test::RunResult r = test::run("render " + scene + " --backend cpu --quiet --aov ambient,depth,reflection -o " +
                                  path("m.pfm"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(folderHoldsOnly(4));
    const Image ambient = readPfm(path("m.ambient.pfm"));
    const Image depth = readPfm(path("m.depth.pfm"));
    EXPECT_EQ(ambient.width, readPfm(path("m.pfm")).width);
    float deepest = 0.0f;
    for (const glm::vec3& p : depth.pixels) deepest = std::max(deepest, p.x);
    EXPECT_GT(deepest, 1.0f);  // distances, not display values

    r = test::run("explain " + scene + " --pixel 1000,0");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("--pixel: (1000, 0) is outside"), std::string::npos) << r.output;
    r = test::run("render " + scene + " --backend cpu --aov ambiant -o " + path("n.png"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("unknown layer 'ambiant'"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(path("n.png")));
}

// An .exr output carries the layers inside it, with the values a PFM beside it would hold.
TEST_F(RenderLayersCommand, AovLayersGoIntoAnExrOutput) {
    const std::string scene = test::sourcePath("scenes/features/reflection.json");
    test::RunResult r = test::run("render " + scene + " --backend cpu --quiet --aov depth,normal -o " + path("m.pfm"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = test::run("render " + scene + " --backend cpu --quiet --bit-depth 32 --aov depth,normal -o " + path("m.exr"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_FALSE(std::filesystem::exists(path("m.depth.exr")));
    const ImageFile exr = readImageFile(path("m.exr"));
    ASSERT_EQ(exr.layers.size(), 2u);
    const Image depth = readPfm(path("m.depth.pfm"));
    const Image normal = readPfm(path("m.normal.pfm"));
    for (const ImageLayer& layer : exr.layers) {
        const bool isDepth = layer.name == "depth";
        ASSERT_TRUE(isDepth || layer.name == "normal") << layer.name;
        ASSERT_EQ(layer.channels, isDepth ? 1 : 3);
        const Image& expected = isDepth ? depth : normal;
        ASSERT_EQ(layer.values.size(), expected.pixels.size() * std::size_t(layer.channels));
        for (std::size_t i = 0; i < expected.pixels.size(); ++i) {
            for (int c = 0; c < layer.channels; ++c) {
                ASSERT_EQ(layer.values[i * std::size_t(layer.channels) + std::size_t(c)], expected.pixels[i][c])
                    << layer.name << " pixel " << i;
            }
        }
    }
    r = test::run("render " + scene + " --backend cpu --quiet --aov depth --crop 0,0,4,4 -o " + path("c.exr"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("--aov renders the layers of one whole image"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace eclair

namespace eclair {
namespace {

const std::vector<RenderLayer> kGpuLayers = {RenderLayer::Ambient,    RenderLayer::Diffuse,    RenderLayer::Specular,
                                             RenderLayer::Reflection, RenderLayer::Refraction, RenderLayer::Background,
                                             RenderLayer::Depth,      RenderLayer::Normal,     RenderLayer::Albedo};

std::vector<LayerValues> gpuLayers(const Scene& scene, const std::vector<RenderLayer>& layers) {
    VulkanContext& context = *test::vulkanContext();
    std::vector<LayerValues> out = renderGpuLayers(context, scene, {}, layers);
    EXPECT_TRUE(context.takeValidationMessages().empty());
    return out;
}

TEST(RenderLayers, GpuTermLayersSumToTheGpuImageWithClampedSamples) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene scene = featureScene("showcase.json", AaMode::Uniform);
    scene.width = 24;
    scene.height = 18;
    scene.render.aa.spp = 2;
    for (PointLight& l : scene.pointLights) l.intensity *= 4.0;
    const RenderResult image = test::renderWith(Backend::Vulkan, scene);
    RenderResult layers;
    layers.layers = gpuLayers(scene, kTerms);
    std::size_t clamped = 0;
    for (const glm::vec3& p : image.image.pixels) clamped += std::max({p.x, p.y, p.z}) >= 1.0f;
    EXPECT_GT(clamped, 10u) << "the test needs clamped samples";
    EXPECT_LE(largestDifference(image.image, all(layers)), 1e-5);
}

TEST(RenderLayers, GpuLayersMatchTheCpuReference) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    Scene scene = featureScene("showcase.json");
    scene.width = 32;
    scene.height = 24;
    const std::vector<LayerValues> gpu = gpuLayers(scene, kGpuLayers);
    const RenderResult cpu = cpuRender(scene, kGpuLayers);
    for (std::size_t l = 0; l < kGpuLayers.size(); ++l) {
        ASSERT_EQ(gpu[l].values.size(), cpu.layers[l].values.size());
        std::size_t off = 0;
        for (std::size_t i = 0; i < gpu[l].values.size(); ++i) {
            const float c = cpu.layers[l].values[i];
            const float tolerance = kGpuLayers[l] == RenderLayer::Depth ? 1e-4f * (1.0f + c) : 1.0f / 255.0f;
            off += std::abs(gpu[l].values[i] - c) > tolerance;
        }
        // The parity gate of the images (robustness catalogue §P2): at most 0.1 % of values off.
        EXPECT_LE(double(off), 1e-3 * double(gpu[l].values.size())) << renderLayerName(kGpuLayers[l]) << ": " << off;
    }
}

}  // namespace
}  // namespace eclair
