// obj_reader_test.cpp — OBJ/MTL meshes load with the documented material mapping and normals, and
// bad OBJ input names the file and line.
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>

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

// Plain "v x y z" lines take a one-pass path; the same lines with a comment after them take the
// general one (split into words, each number through parseNumber). Both give the same bits.
TEST_F(ObjReader, PlainVertexLinesReadLikeTheGeneralWay) {
    const unsigned seed = 20261215;
    std::cout << "[ seed     ] " << seed << "\n";
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coordinate(-1000.0, 1000.0);
    std::string plain, commented;
    const int count = 3000;
    for (int i = 0; i < count; ++i) {
        std::string line = "v";
        for (int k = 0; k < 3; ++k) {
            char number[40];
            // 1 to 19 significant digits: short ones take the fast path, long ones from_chars.
            std::snprintf(number, sizeof number, rng() % 2 ? " %.*g" : "\t%.*e", int(1 + rng() % 19), coordinate(rng));
            line += number;
        }
        plain += line + "\n";
        commented += line + " # vertex\n";
    }
    for (int i = 1; i + 2 <= count; i += 3) {
        const std::string face = "f " + std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 2) + "\n";
        plain += face;
        commented += face;
    }
    const Scene a = readObj(write("plain.obj", plain));
    const Scene b = readObj(write("commented.obj", commented));
    ASSERT_EQ(a.triangles.size(), b.triangles.size()) << "seed " << seed;
    ASSERT_GT(a.triangles.size(), std::size_t(count / 4)) << "seed " << seed;
    for (std::size_t t = 0; t < a.triangles.size(); ++t) {
        for (std::size_t k = 0; k < 3; ++k) {
            ASSERT_EQ(a.triangles[t].vertex[k], b.triangles[t].vertex[k]) << "seed " << seed << ", triangle " << t;
        }
    }
    // What the one-pass path does not take is read, or refused, the general way, at its line.
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 2000000\n"),
              "bad.obj:2: \"2000000\" is out of range (coordinates must be within +-1e+06)");
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 1e\n"), "bad.obj:2: expected a number, got \"1e\"");
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 1.5.2\n"), "bad.obj:2: expected a number, got \"1.5.2\"");
    EXPECT_EQ(errorFor("v 0 0 0\nvn 1 0\n"), "bad.obj:2: vn needs 3 numbers");
    Scene w = readObj(write("w.obj", "v 0 0 0 1\nv +1 0 0\nv 0 1 0#c\nf 1 2 3\n"));
    ASSERT_EQ(w.triangles.size(), 1u);
    EXPECT_EQ(w.triangles[0].vertex[1], Vec3(1, 0, 0));
}

TEST_F(ObjReader, MissingFileNamesThePath) {
    try {
        readObj((dir_ / "nope.obj").string());
        FAIL() << "no error";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("nope.obj: cannot open OBJ file"), std::string::npos) << e.what();
    }
}

// The reproductions of the hostile-input report: wherever a line ends, the check and the read
// see the same line, so an index out of range is an error and never a read past the vertices.
TEST_F(ObjReader, LoneCarriageReturnEndsALineForTheCheckAndTheRead) {
    EXPECT_EQ(errorFor("v 0 0 0\nv 1 0 0\nv 0 1 0\n#\rf 1 2 900000\n"),
              "bad.obj:5: face refers to vertex 900000 but 3 are defined so far");
    EXPECT_EQ(errorFor("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 4\r"), "bad.obj:4: face refers to vertex 4 but 3 are defined so far");
    EXPECT_EQ(errorFor("v 0 0 0\r\nv 1 0 0\r\n# note\rf 1 2 -3\r\n"),
              "bad.obj:4: face refers to vertex -3 but 2 are defined so far");
    Scene mac = readObj(write("mac.obj", "v 0 0 0\rv 1 0 0\rv 0 1 0\r# comment\rf 1 2 3\r"));
    ASSERT_EQ(mac.triangles.size(), 1u);
    EXPECT_EQ(mac.triangles[0].vertex[1], Vec3(1, 0, 0));
}

TEST_F(ObjReader, FormFeedAndVerticalTabSeparateWordsLikeSpaces) {
    Scene s = readObj(write("ff.obj", "v\f0 0 1\nv\v1 0 1\nv 0\f1\t1\nf\f1 2 3\n"));
    ASSERT_EQ(s.triangles.size(), 1u);
    EXPECT_EQ(s.triangles[0].vertex[0], Vec3(0, 0, 1));
    EXPECT_EQ(s.triangles[0].vertex[2], Vec3(0, 1, 1));
}

// A regular n-gon of radius 1 in the z = 0 plane, as OBJ text, then a triangle after it.
std::string ngonThenTriangle(int n) {
    std::string text;
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * M_PI * k / n;
        text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
    }
    text += "v 5 5 1\nv 6 5 1\nv 5 6 1\nf";
    for (int k = 1; k <= n; ++k) (text += ' ') += std::to_string(k);
    text += "\nf " + std::to_string(n + 1) + " " + std::to_string(n + 2) + " " + std::to_string(n + 3) + "\n";
    return text;
}

TEST_F(ObjReader, FacesOfMoreThan255VerticesAreTriangulatedWhole) {
    const int n = 300;
    Scene s = readObj(write("ngon.obj", ngonThenTriangle(n)));
    ASSERT_EQ(s.triangles.size(), std::size_t(n - 2 + 1));
    double area = 0.0;
    for (std::size_t i = 0; i + 1 < s.triangles.size(); ++i) {
        const Triangle& t = s.triangles[i];
        const Vec3 normal = glm::cross(t.vertex[1] - t.vertex[0], t.vertex[2] - t.vertex[0]);
        EXPECT_GT(normal.z, 0.0) << "triangle " << i << " keeps the face's winding";
        area += 0.5 * normal.z;
    }
    EXPECT_NEAR(area, 0.5 * n * std::sin(2.0 * M_PI / n), 1e-4) << "the whole 300-gon, not a sliver of it";
    const Triangle& last = s.triangles.back();
    EXPECT_EQ(last.vertex[0], Vec3(5, 5, 1)) << "the face after the 300-gon is still in step";
    EXPECT_EQ(last.vertex[2], Vec3(5, 6, 1));
}

TEST_F(ObjReader, FaceOverTheVertexLimitIsAnError) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
    for (std::size_t k = 0; k <= kMaxFaceVertices; ++k) (text += ' ') += std::to_string(k % 3 + 1);
    EXPECT_EQ(errorFor(text), "bad.obj:4: a face of 65537 vertices is more than the limit of 65536");
}

TEST_F(ObjReader, MtlErrorsNameTheObjLineAndTheMaterialFileLine) {
    const std::string obj = "mtllib m.mtl\n" + std::string(kQuad) + "f 1 2 3\n";
    const std::string prefix = "bad.obj:1: mtllib: " + (dir_ / "m.mtl").string();
    write("m.mtl", "newmtl a\nKd 1 1\n");
    EXPECT_EQ(errorFor(obj), prefix + ":2: Kd needs 1 or 3 numbers, got 2");
    write("m.mtl", "Kd 1 1 1\n");
    EXPECT_EQ(errorFor(obj), prefix + ":1: Kd before any newmtl");
    write("m.mtl", "newmtl a\nillum 12\n");
    EXPECT_EQ(errorFor(obj), prefix + ":1: material \"a\": illum 12 is not supported (0-9 are)");
    write("m.mtl", "newmtl a\nNs inf\n");
    EXPECT_EQ(errorFor(obj), prefix + ":2: not a finite number: \"inf\"");
}

TEST_F(ObjReader, MtllibThatIsADirectoryIsAnError) {
    fs::create_directories(dir_ / "lib.mtl");
    EXPECT_EQ(errorFor("mtllib lib.mtl\n" + std::string(kQuad) + "f 1 2 3\n"),
              "bad.obj:1: mtllib: " + (dir_ / "lib.mtl").string() + ": cannot read material file: is a directory");
}

TEST_F(ObjReader, DissolveWinsOverTrAndAGreyColourNeedsOneNumber) {
    write("m.mtl", "newmtl a\nillum 4\nd 0.25\nTr 0.9\nKd 0.5\nnewmtl b\nillum 4\nTr 0.125\n");
    Scene s = readObj(write("m.obj", "mtllib m.mtl\n" + std::string(kQuad) + "usemtl a\nf 1 2 3\nusemtl b\nf 1 3 4\n"));
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_DOUBLE_EQ(s.materials[0].kt, 0.75);
    EXPECT_EQ(s.materials[0].diffuse, Vec3(0.5));
    EXPECT_DOUBLE_EQ(s.materials[1].kt, 0.125);
}

TEST_F(ObjReader, NulBytesInAnObjAreEscapedInTheMessage) {
    EXPECT_EQ(errorFor(std::string("v 0 0 0\nv 1 \0 0\n", 16)), "bad.obj:2: expected a number, got \"\\x00\"");
}

}  // namespace
}  // namespace eclair
