// The OBJ loader reads the forms meshes are written in, and refuses anything
// else with the file, the line and the reason; no input makes it crash.
#include "geometry/obj_mesh.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace {

using tether::shapes::Mesh;
using tether::shapes::parse_obj;

using Tri = std::array<uint32_t, 3>;

Mesh parsed(const std::string &text) {
    Mesh m;
    std::string error;
    EXPECT_TRUE(parse_obj(text, "t.obj", &m, &error)) << error;
    return m;
}

std::string refused(const std::string &text) {
    Mesh m;
    std::string error;
    EXPECT_FALSE(parse_obj(text, "t.obj", &m, &error)) << text;
    return error;
}

TEST(ObjMesh, ReadsVerticesAndEveryFaceReferenceForm) {
    const Mesh m = parsed(
        "# a comment\n"
        "v 0 0 0\nv 1 0 0\nv 1 1 0 1.0\nv 0 1 0\n"
        "vt 0 0\nvn 0 0 1\ng group\no object\ns off\nusemtl red\n"
        "f 1 2 3\n"
        "f 1/1 3/1 4/1\n"
        "f 1//1 2//1 4//1   # trailing comment\n"
        "f 2/1/1 3/1/1 4/1/1\n");
    ASSERT_EQ(m.vertices.size(), 4u);
    EXPECT_EQ(m.vertices[2], tether::shapes::Vec3(1, 1, 0));
    const std::vector<Tri> expected = {{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}};
    EXPECT_EQ(m.triangles, expected);
}

TEST(ObjMesh, NegativeIndicesCountBackFromTheLastVertex) {
    const Mesh m = parsed("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -1 -2\n");
    const std::vector<Tri> expected = {{0, 1, 2}, {0, 3, 2}};
    EXPECT_EQ(m.triangles, expected);
}

TEST(ObjMesh, PolygonsBecomeFansAndCrlfIsFine) {
    const Mesh m = parsed("v 0 0 0\r\nv 1 0 0\r\nv 2 1 0\r\nv 1 2 0\r\nv 0 1 0\r\nf 1 2 3 4 5\r\n");
    const std::vector<Tri> expected = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
    EXPECT_EQ(m.triangles, expected);
}

TEST(ObjMesh, RefusesMalformedLinesWithTheirLineNumber) {
    EXPECT_EQ(refused("v 0 0 0\nv 1 x 0\n"), "t.obj:2: 'v' coordinate 'x' is not a finite number");
    EXPECT_EQ(refused("v 0 0\n"), "t.obj:1: 'v' needs x y z (and an optional w), got 2 values");
    EXPECT_EQ(refused("v 0 0 nan\n"), "t.obj:1: 'v' coordinate 'nan' is not a finite number");
    EXPECT_EQ(refused("v 0 0 1e999\n"), "t.obj:1: 'v' coordinate '1e999' is not a finite number");
    EXPECT_EQ(refused("v 0 0 0\nv 1 0 0\nf 1 2\n"), "t.obj:3: 'f' needs at least 3 vertices, got 2");
    EXPECT_EQ(refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n"), "t.obj:4: 'f' uses vertex 2 twice");
    EXPECT_EQ(refused("v 0 0 0\nv 1 0 0\nv 0 1 0\nf a 2 3\n"), "t.obj:4: face reference 'a' does not start with a vertex index");
    EXPECT_EQ(refused("v 0 0 0\nbogus 1 2\n"), "t.obj:2: unknown statement 'bogus'");
}

TEST(ObjMesh, RefusesIndicesOutOfRange) {
    const std::string three = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    EXPECT_EQ(refused(three + "f 1 2 0\n"), "t.obj:4: face reference '0': vertex index 0 (OBJ counts from 1)");
    EXPECT_EQ(refused(three + "f 1 2 4\n"), "t.obj:4: face reference '4': vertex 4 is out of range (3 vertices read so far)");
    EXPECT_EQ(refused(three + "f 1 2 -4\n"), "t.obj:4: face reference '-4': vertex -4 is out of range (3 vertices read so far)");
    EXPECT_EQ(refused(three + "f 1 2 99999999999999999999999\n"),
              "t.obj:4: face reference '99999999999999999999999': vertex index out of range");
    EXPECT_EQ(refused(three + "f 1 2 4294967298\n"),
              "t.obj:4: face reference '4294967298': vertex 4294967298 is out of range (3 vertices read so far)");
}

TEST(ObjMesh, RefusesFilesWithoutFaces) {
    EXPECT_EQ(refused(""), "t.obj: no faces (a mesh needs at least one 'f' line)");
    EXPECT_EQ(refused("v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "t.obj: no faces (a mesh needs at least one 'f' line)");
}

TEST(ObjMesh, FilesThatCannotBeReadNameTheirPath) {
    Mesh m;
    std::string error;
    EXPECT_FALSE(tether::shapes::load_obj("/nonexistent/mesh.obj", &m, &error));
    EXPECT_EQ(error, "/nonexistent/mesh.obj: cannot open: No such file or directory");
    const std::string dir = std::filesystem::temp_directory_path().string();
    EXPECT_FALSE(tether::shapes::load_obj(dir, &m, &error));
    EXPECT_EQ(error, dir + ": not a regular file");
}

TEST(ObjMesh, LoadsAFile) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "tether_obj_mesh_test.obj";
    std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 3 2\n";
    Mesh m;
    std::string error;
    EXPECT_TRUE(tether::shapes::load_obj(path.string(), &m, &error)) << error;
    EXPECT_EQ(m.triangles.size(), 1u);
    std::filesystem::remove(path);
}

// Random bytes and random cuts and changes of a valid file: every outcome is
// either a mesh whose indices are all in range or an error naming the file.
TEST(ObjMesh, GarbageNeverCrashesAndEveryErrorNamesTheFile) {
    const std::string valid = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 1\nf 1 2 3\nf -1 -2 -3 1/2/3\n";
    std::mt19937 rng(11);
    for (int trial = 0; trial < 3000; ++trial) {
        std::string text = valid;
        if (trial % 3 == 0) {
            text.resize(rng() % 200);
            for (char &c : text) c = char(rng() % 256);
        } else {
            for (int k = 0; k < 1 + int(rng() % 4); ++k) text[rng() % text.size()] = "0123456789-/ \nvf#.e"[rng() % 19];
            text.resize(rng() % (text.size() + 1));
        }
        Mesh m;
        std::string error;
        if (parse_obj(text, "g.obj", &m, &error)) {
            for (const Tri &t : m.triangles)
                for (uint32_t i : t) ASSERT_LT(i, m.vertices.size());
        } else {
            ASSERT_EQ(error.rfind("g.obj", 0), 0u) << error;
        }
    }
}

}  // namespace
