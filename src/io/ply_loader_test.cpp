#include "io/ply_loader.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "core/error.h"
#include "support/test_support.h"

// PLY meshes in every encoding give the same mesh; every way a file can be wrong is an error
// with its place; the Bitterli scenes' binary meshes load.

namespace glint {
namespace {

const char* const kAsciiSquare = R"(ply
format ascii 1.0
comment a unit square as one quad, with normals, uvs and 8-bit colours
element vertex 4
property float x
property float y
property float z
property float nx
property float ny
property float nz
property float u
property float v
property uchar red
property uchar green
property uchar blue
element face 1
property list uchar int vertex_indices
end_header
0 0 0 0 0 1 0 0 255 0 0
1 0 0 0 0 1 1 0 0 255 0
1 1 0 0 0 1 1 1 0 0 255
0 1 0 0 0 1 0 1 255 255 255
4 0 1 2 3
)";

// The same square in binary, with the byte order asked for.
std::string binary_square(bool big_endian) {
    std::string s = std::string("ply\nformat ") +
                    (big_endian ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float "
                    "z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty float "
                    "u\nproperty float v\nproperty uchar red\nproperty uchar green\nproperty uchar "
                    "blue\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    auto put = [&](auto value) {
        char b[sizeof value];
        std::memcpy(b, &value, sizeof value);
        if (big_endian != (std::endian::native == std::endian::big))
            std::reverse(b, b + sizeof value);
        s.append(b, sizeof value);
    };
    const float v[4][8] = {{0, 0, 0, 0, 0, 1, 0, 0},
                           {1, 0, 0, 0, 0, 1, 1, 0},
                           {1, 1, 0, 0, 0, 1, 1, 1},
                           {0, 1, 0, 0, 0, 1, 0, 1}};
    const uint8_t c[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
    for (int i = 0; i < 4; ++i) {
        for (float f : v[i]) put(f);
        for (uint8_t b : c[i]) put(b);
    }
    put(uint8_t(4));
    for (int32_t i : {0, 1, 2, 3}) put(i);
    return s;
}

TEST(Ply, EveryEncodingGivesTheSameMesh) {
    Diagnostics diagnostics;
    const TriangleMesh ascii = read_ply_from_memory(kAsciiSquare, "square.ply", diagnostics);
    ASSERT_EQ(ascii.positions.size(), 4u);
    EXPECT_EQ(ascii.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));  // the quad fanned
    EXPECT_EQ(ascii.normals[2], Vec3(0, 0, 1));
    EXPECT_EQ(ascii.uvs[2], Vec2(1, 0));  // v flipped: PLY's v runs up the image, glint's down
    EXPECT_EQ(ascii.colors[1], Vec4(0, 1, 0, 1));
    for (bool big : {false, true}) {
        SCOPED_TRACE(big ? "big-endian" : "little-endian");
        const TriangleMesh b = read_ply_from_memory(binary_square(big), "square.ply", diagnostics);
        EXPECT_EQ(b.positions, ascii.positions);
        EXPECT_EQ(b.normals, ascii.normals);
        EXPECT_EQ(b.uvs, ascii.uvs);
        EXPECT_EQ(b.colors, ascii.colors);
        EXPECT_EQ(b.indices, ascii.indices);
    }
    EXPECT_TRUE(diagnostics.warnings.empty());
}

TEST(Ply, BadFilesAreErrorsWithThePlace) {
    const std::string good = kAsciiSquare;
    auto expect_error = [](const std::string& text, const std::string& words) {
        Diagnostics diagnostics;
        try {
            read_ply_from_memory(text, "bad.ply", diagnostics);
            ADD_FAILURE() << "accepted: " << words;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("bad.ply"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        s.replace(s.find(from), from.size(), to);
        return s;
    };
    expect_error("not a ply file", "not a PLY file");
    expect_error(replaced("end_header\n", ""), "header line 18: unknown header keyword");
    expect_error(replaced("4 0 1 2 3", "4 0 1 2 7"), "face 0: vertex index 7 is out of range");
    expect_error(replaced("4 0 1 2 3", "4 0 1"), "face 0: file ends early");
    expect_error(replaced("1 1 0 0 0 1 1 1", "1 nan 0 0 0 1 1 1"), "vertex 2");
    expect_error(replaced("format ascii", "format utf8"), "unknown format");
    expect_error(replaced("element vertex 4", "element vertex 99999999999"), "at most");
    expect_error(replaced("property float x\n", ""), "x, y and z");
    std::string truncated = binary_square(false);
    expect_error(truncated.substr(0, truncated.size() - 3), "face 0: file ends early");
}

TEST(Ply, UnusedContentIsWarnedOnceByName) {
    std::string s = kAsciiSquare;
    s.replace(s.find("element face"), 0, "element material 1\nproperty float shine\n");
    s.replace(s.find("4 0 1 2 3"), 0, "0.5\n");
    Diagnostics diagnostics;
    read_ply_from_memory(s, "square.ply", diagnostics);
    ASSERT_EQ(diagnostics.warnings.size(), 1u);
    EXPECT_NE(diagnostics.warnings[0].find("element 'material'"), std::string::npos);
}

TEST(Ply, TheBitterliScenesMeshesLoad) {
    GLINT_REQUIRE_SHARED();
    Diagnostics diagnostics;
    const TriangleMesh mesh =
        read_ply((test::assets_dir() /
                  "scenes-pbrt-mitsuba/bitterli-pbrt-v4/veach-bidir/pbrt/models/Mesh004.ply")
                     .string(),
                 diagnostics);
    EXPECT_EQ(mesh.triangle_count(), 62u);
    EXPECT_EQ(mesh.uvs.size(), mesh.positions.size());
}

}  // namespace
}  // namespace glint
