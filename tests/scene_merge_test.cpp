// scene_merge_test.cpp — merging many parts into one scene stays linear: the triangle array
// grows geometrically instead of being copied again for each part.
#include <cmath>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace eclair
