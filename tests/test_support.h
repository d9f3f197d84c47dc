// test_support.h — shared helpers: one validated Vulkan context per test process, rendering a
// scene on either backend, scenes from inline JSON, paths into the source tree.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "scene/render_result.h"
#include "scene/scene.h"
#include "vulkan/vulkan_context.h"

namespace eclair::test {

// The shared context (validation on), or nullptr when this machine has no Vulkan device.
// Device: $ECLAIR_TEST_DEVICE, default "llvmpipe".
VulkanContext* vulkanContext();
// Why vulkanContext() is null.
std::string vulkanUnavailableReason();
// True when $ECLAIR_REQUIRE_VULKAN=1: a missing device fails instead of skipping.
bool vulkanRequired();

// Renders on the backend; for Vulkan also fails the test on any validation message.
RenderResult renderWith(Backend backend, const Scene& scene);

Scene sceneFromJson(const std::string& json);
std::string sourcePath(const std::string& relative);
const char* backendName(Backend backend);

// A material that contributes nothing until a test sets its coefficients: ka = kd = ks = 0,
// n = 1, Sd = Ss = 1.
Material blankMaterial(const std::string& name = "");
// Appends `m` to the scene's materials; returns its index.
std::uint32_t addMaterial(Scene& s, Material m);

// How many pixels of `tested` differ from `reference` in any channel, however little.
long differingPixels(const Image& tested, const Image& reference);
// The scene with its image size overridden (SceneOverrides).
Scene sized(Scene s, int width, int height);
// A 1 × 1 image whose pixel-centre ray runs exactly from `from` through `at` (whatever the fov:
// the pixel centre is the image centre); nothing else set.
Scene onePixelScene(const Vec3& from, const Vec3& at, const Vec3& up = {0, 1, 0});

}  // namespace eclair::test

// Skips (or fails, under ECLAIR_REQUIRE_VULKAN=1) a test that needs Vulkan when none exists.
#define ECLAIR_REQUIRE_VULKAN_OR_SKIP()                                                  \
    do {                                                                                 \
        if (!::eclair::test::vulkanContext()) {                                          \
            if (::eclair::test::vulkanRequired())                                        \
                FAIL() << "Vulkan required: " << ::eclair::test::vulkanUnavailableReason(); \
            GTEST_SKIP() << "no Vulkan device: " << ::eclair::test::vulkanUnavailableReason(); \
        }                                                                                \
    } while (0)
