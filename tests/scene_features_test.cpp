// scene_features_test.cpp — the feature set is exactly what the scene uses.
#include <gtest/gtest.h>

#include "scene/scene_features.h"
#include "test_support.h"

namespace eclair {
namespace {

TEST(SceneFeatures, MatteSceneNeedsOnlyLightsAndShadows) {
    Scene s = test::sceneFromJson(R"({
      "materials": {"m": {"ks": 0}},
      "lights": [{"type": "point", "position": [0,5,0]}],
      "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "m"}]})");
    SceneFeatures f = deriveFeatures(s);
    EXPECT_EQ(f.describe(), "point-lights shadows spheres");
}

TEST(SceneFeatures, EachMaterialPropertyTurnsOnItsFeature) {
    Scene s = test::sceneFromJson(R"({
      "render": {"ray_attenuation": [1, 0.1, 0]},
      "materials": {"glass": {"kt": 0.5, "kr": 0.1, "fresnel": true}},
      "lights": [{"type": "area", "corner": [0,5,0], "edge_u": [1,0,0], "edge_v": [0,0,1],
                  "attenuation": [1, 0, 0.1]}],
      "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "glass"}]})");
    EXPECT_EQ(deriveFeatures(s).describe(),
              "area-lights shadows transparent-shadows specular fresnel light-attenuation "
              "reflection refraction ray-attenuation spheres");
}

TEST(SceneFeatures, DepthZeroTurnsOffTheRayTree) {
    Scene s = test::sceneFromJson(R"({
      "render": {"max_depth": 0, "shadows": false},
      "materials": {"glass": {"kt": 0.5, "kr": 0.5, "ks": 0}},
      "lights": [{"type": "point", "position": [0,5,0]}],
      "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "glass"}]})");
    SceneFeatures f = deriveFeatures(s);
    EXPECT_FALSE(f.reflection);
    EXPECT_FALSE(f.refraction);
    EXPECT_FALSE(f.shadows);
    EXPECT_EQ(f.describe(), "point-lights spheres");
}

TEST(SceneFeatures, PlanesAreTheirOwnFeature) {
    Scene s = test::sceneFromJson(R"({
      "materials": {"m": {"ks": 0}},
      "lights": [{"type": "point", "position": [0,5,0]}],
      "objects": [{"type": "plane", "point": [0,-1,0], "normal": [0,1,0], "material": "m"}]})");
    SceneFeatures f = deriveFeatures(s);
    EXPECT_TRUE(f.planes);
    EXPECT_EQ(f.describe(), "point-lights shadows planes");  // planes alone cast shadows
    s.planes.clear();
    EXPECT_FALSE(deriveFeatures(s).planes);
}

TEST(SceneFeatures, StackHoldsOneEntryPerLevelPlusOne) {
    EXPECT_EQ(stackSizeFor(0), 1u);
    EXPECT_EQ(stackSizeFor(1), 2u);
    EXPECT_EQ(stackSizeFor(6), 7u);
}

}  // namespace
}  // namespace eclair
