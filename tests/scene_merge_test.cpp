// scene_merge_test.cpp — merging many parts into one scene stays linear: the triangle array
// grows geometrically instead of being copied again for each part.
#include <cmath>

#include <gtest/gtest.h>

#include "scene/errors.h"
#include "scene/scene_merge.h"

namespace eclair {
namespace {

// fuzz_scene found it: 64 mesh includes spent most of their time copying triangles.
TEST(SceneMerge, ManyPartsReallocateTheTrianglesLogarithmicallyOften) {
    Scene part;
    part.materials.push_back(Material{});
    Triangle t;
    t.vertex = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    part.triangles.assign(3, t);
    Scene scene;
    int moves = 0;
    const Triangle* data = nullptr;
    const int parts = 1000;
    for (int i = 0; i < parts; ++i) {
        mergeScene(scene, part, MergeOptions{}, "part");
        if (scene.triangles.data() != data) ++moves, data = scene.triangles.data();
    }
    ASSERT_EQ(scene.triangles.size(), std::size_t(3 * parts));
    EXPECT_LE(moves, 2 * int(std::log2(3.0 * parts)) + 2) << "an exact reserve per part moves the array " << parts << " times";
}

// Includes that repeat each other multiply primitives: the total is refused before any is copied.
TEST(SceneMerge, MoreThanThePrimitiveLimitIsRefusedBeforeCopying) {
    Scene part;
    part.materials.push_back(Material{});
    part.spheres.assign(6, Sphere{});
    part.planes.assign(2, Plane{});
    MergeOptions options;
    options.maxPrimitives = 20;
    Scene scene;
    mergeScene(scene, part, options, "a.json: objects[0].file");
    mergeScene(scene, part, options, "a.json: objects[1].file");
    try {
        mergeScene(scene, part, options, "a.json: objects[2].file");
        FAIL() << "a third part of 8 passes the limit of 20";
    } catch (const SceneError& e) {
        EXPECT_STREQ(e.what(), "a.json: objects[2].file: the scene would hold 24 primitives, more than the limit of 20");
    }
    EXPECT_EQ(primitiveCount(scene), 16u) << "nothing of the refused part is copied";
    EXPECT_EQ(scene.materials.size(), 2u);
}

}  // namespace
}  // namespace eclair
