// obj_reader_test.cpp — OBJ/MTL meshes load with the documented material mapping and normals, and
// bad OBJ input names the file and line.
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "io/obj_reader.h"
#include "scene/errors.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

class ObjReader : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("eclair_obj_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& text) {
        fs::path p = dir_ / name;
        std::ofstream(p) << text;
        return p.string();
    }
    std::string errorFor(const std::string& objText) {
        std::string path = write("bad.obj", objText);
        try {
            readObj(path);
        } catch (const SceneError& e) {
            std::string what = e.what();
            return what.substr(what.find("bad.obj"));
        }
        return "";
    }
    fs::path dir_;
};

const char* kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

TEST_F(ObjReader, FacetedAndSmoothFacesAndTheDefaultMaterial) {
    Scene s = readObj(write("m.obj", std::string(kQuad) + "vn 0 0 2\nf 1 2 3 4\nf 1//1 3//1 4//1\n"));
    ASSERT_EQ(s.triangles.size(), 3u);  // the quad is split in two
    EXPECT_FALSE(s.triangles[0].smooth);
    EXPECT_TRUE(s.triangles[2].smooth);
    EXPECT_EQ(s.triangles[2].normal[0], Vec3(0, 0, 1));  // normalised
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
}

TEST_F(ObjReader, MtlIllumModelsMapOntoTheModel) {
    write("m.mtl", R"(newmtl matte
illum 1
Kd 0.5 0.25 1
Ks 1 1 1
newmtl plastic
illum 2
Ka 0.1 0.2 0.3
Kd 1 1 1
Ks 0.5 0.5 0.5
Ns 40
newmtl mirror
illum 3
Ks 0.8 0.8 0.8
newmtl glass
illum 7
Ks 0.1 0.1 0.1
d 0.25
Ni 1.5
)");
    // The mtllib name differs in case from the file, as files made on Windows often do.
    Scene s = readObj(write("m.obj", std::string("mtllib M.MTL\n") + kQuad +
                                       "usemtl matte\nf 1 2 3\nusemtl plastic\nf 1 3 4\n"
                                       "usemtl mirror\nf 1 2 4\nusemtl glass\nf 2 3 4\n"));
    ASSERT_EQ(s.materials.size(), 4u);
    const Material &matte = s.materials[0], &plastic = s.materials[1], &mirror = s.materials[2], &glass = s.materials[3];
    EXPECT_EQ(matte.diffuse, Vec3(0.5, 0.25, 1));
    EXPECT_EQ(matte.kd, 1.0);
    EXPECT_EQ(matte.ks, 0.0);
    EXPECT_EQ(plastic.ks, 1.0);
    EXPECT_EQ(plastic.specular, Vec3(0.5));
    EXPECT_EQ(plastic.shininess, 40.0);
    EXPECT_NEAR(plastic.ka, 0.3, 1e-6);
    EXPECT_EQ(plastic.kr, 0.0);
    EXPECT_NEAR(mirror.kr, 0.8, 1e-6);
    EXPECT_NEAR(glass.kt, 0.75, 1e-6);
    EXPECT_NEAR(glass.ior, 1.5, 1e-6);
    EXPECT_TRUE(glass.fresnel);
    EXPECT_EQ(s.triangles[3].material, 3u);
}

TEST_F(ObjReader, ZeroAreaFacesAreDroppedAndCounted) {
    Scene s = readObj(write("m.obj", std::string(kQuad) + "f 1 2 3\nf 1 2 2\n"));
    EXPECT_EQ(s.triangles.size(), 1u);
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_NE(s.notes[0].find("dropped 1 zero-area face"), std::string::npos);
}

TEST_F(ObjReader, BadInputNamesFileAndLine) {
    EXPECT_EQ(errorFor(std::string(kQuad) + "f 1 2 9\n"), "bad.obj:5: face refers to vertex 9 but 4 are defined so far");
    EXPECT_EQ(errorFor(std::string(kQuad) + "f 1 2\n"), "bad.obj:5: a face needs at least 3 vertices, got 2");
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 nan 0\n"), "bad.obj:2: not a finite number: \"nan\"");
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0\n"), "bad.obj:2: v needs 3 numbers");
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 zero\n"), "bad.obj:2: expected a number, got \"zero\"");
    EXPECT_EQ(errorFor(std::string(kQuad) + "vn 0 0 1\nf 1//1 2//2 3//1\n"),
              "bad.obj:6: face refers to normal 2 but 1 are defined so far");
    EXPECT_EQ(errorFor("mtllib missing.mtl\n" + std::string(kQuad) + "f 1 2 3\n").substr(0, 54),
              "bad.obj:1: mtllib: material file \"missing.mtl\" not fou");
    EXPECT_EQ(errorFor("v 0 0 0\n"), "bad.obj: the OBJ file has no faces with area");
    EXPECT_EQ(errorFor(std::string(kQuad) + "f 1 2 3\n  f 1 3"), "bad.obj:6: a face needs at least 3 vertices, got 2");
}

TEST_F(ObjReader, MissingFileNamesThePath) {
    try {
        readObj((dir_ / "nope.obj").string());
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("nope.obj: cannot open OBJ file"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace eclair
