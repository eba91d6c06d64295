#include "io/environment_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "io/image_io.h"
#include "io/scene_loader.h"
#include "support/cli_run.h"
#include "support/test_support.h"

// Environment maps from files: Radiance RGBE, EXR and PFM; the scene format's "environment"
// and the command line's --env; every way a map can be unusable.

namespace glint {
namespace {

using test::TempDir;

// A flat (not run-length encoded) RGBE file; every value here is exact in RGBE.
std::string rgbe_file(int width, int height, const std::vector<Color>& texels) {
    std::string s = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(height) + " +X " +
                    std::to_string(width) + "\n";
    for (Color c : texels) {
        float v = std::max({c.x, c.y, c.z});
        int e = 0;
        float m = std::frexp(v, &e);
        float scale = m * 256.0f / v;
        s += char(int(c.x * scale));
        s += char(int(c.y * scale));
        s += char(int(c.z * scale));
        s += char(e + 128);
    }
    return s;
}

TEST(EnvironmentMap, RadianceRgbeIsReadExactlyRowZeroAtTheTop) {
    TempDir dir;
    std::vector<Color> texels = {Color(1, 0.5f, 0.25f), Color(2, 2, 2), Color(0.5f, 1, 1),
                                 Color(8, 4, 1),        Color(1, 1, 1), Color(0.25f, 0.5f, 1),
                                 Color(4, 2, 1),        Color(1, 2, 4)};
    std::string path = dir.file("sky.hdr", rgbe_file(4, 2, texels));
    Diagnostics diagnostics;
    Texture map = read_environment_map(path, diagnostics);
    ASSERT_EQ(map.width, 4);
    ASSERT_EQ(map.height, 2);
    for (size_t i = 0; i < texels.size(); ++i) {
        // RGBE keeps 8 bits of mantissa per channel below the largest.
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(map.texels[i][c], texels[i][c], texels[i][c] / 64.0f) << i << " " << c;
    }
    EXPECT_TRUE(diagnostics.warnings.empty());
}

TEST(EnvironmentMap, TheSceneFoldersSkyIsADaylightSkyWithASun) {
    Diagnostics diagnostics;
    Texture map =
        read_environment_map(std::string(GLINT_SOURCE_DIR) + "/scenes/sky.hdr", diagnostics);
    EXPECT_EQ(map.width, 2 * map.height);
    float brightest = 0.0f;
    for (const Vec4& t : map.texels) brightest = std::max(brightest, t.x);
    EXPECT_GT(brightest, 500.0f);  // the sun
    const Vec4 zenith = map.texel(0, 0), ground = map.texel(0, map.height - 1);
    EXPECT_GT(zenith.z, zenith.x);                              // blue above
    EXPECT_LT(std::max({ground.x, ground.y, ground.z}), 0.5f);  // dim ground below
}

TEST(EnvironmentMap, UnusableMapsAreErrorsNamingTheFile) {
    TempDir dir;
    Diagnostics diagnostics;
    auto expect_error = [&](const std::string& path, const std::string& words) {
        try {
            read_environment_map(path, diagnostics);
            ADD_FAILURE() << path << " was accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    expect_error(dir.file("sky.png", "not an image"), "unknown environment map format");
    expect_error(dir.file("sky.hdr", "#?RADIANCE\ngarbage"), "cannot decode");
    expect_error(dir.file("text.hdr", "just text"), "not a Radiance RGBE");
    expect_error((dir.path() / "missing.hdr").string(), "no such file");
    Image negative(4, 2);
    negative.at(3, 1) = Color(1, -1, 0);
    write_image((dir.path() / "negative.pfm").string(), negative, {});
    expect_error((dir.path() / "negative.pfm").string(), "texel (3, 1)");
    Image not_finite(4, 2);
    not_finite.at(0, 0) = Color(NAN, 0, 0);
    write_image((dir.path() / "nan.exr").string(), not_finite, {});
    expect_error((dir.path() / "nan.exr").string(), "must be finite");
}

TEST(EnvironmentMap, AMapThatIsNotTwoToOneIsWarnedOnce) {
    TempDir dir;
    write_image((dir.path() / "square.pfm").string(), Image(8, 8), {});
    Diagnostics diagnostics;
    read_environment_map((dir.path() / "square.pfm").string(), diagnostics);
    ASSERT_EQ(diagnostics.warnings.size(), 1u);
    EXPECT_NE(diagnostics.warnings[0].find("not equirectangular"), std::string::npos);
}

TEST(EnvironmentMap, SceneFilesAndTheCommandLineSetIt) {
    TempDir dir;
    dir.file("sky.hdr", rgbe_file(4, 2, std::vector<Color>(8, Color(1, 1, 1))));
    std::string scene = dir.file("s.json", R"({"environment": {"map": "sky.hdr", "intensity": 2,
        "rotation": 30}, "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1}]})");
    Diagnostics diagnostics;
    Scene loaded = load_scene(scene, diagnostics);
    ASSERT_TRUE(loaded.environment.has_map());
    EXPECT_FLOAT_EQ(loaded.environment.intensity, 2.0f);
    EXPECT_FLOAT_EQ(loaded.environment.rotation_degrees, 30.0f);
    // An environment is light: no default sky, no warning.
    EXPECT_EQ(loaded.ambient_light, Color(0.0f));
    EXPECT_TRUE(diagnostics.warnings.empty()) << diagnostics.warnings[0];

    for (auto [json, words] :
         {std::pair{R"({"environment": {"intensity": 2}})", "'map'"},
          std::pair{R"({"environment": {"map": "sky.hdr", "intensity": -1}})", "not negative"},
          std::pair{R"({"environment": {"map": "sky.hdr", "rotaton": 3}})", "rotaton"}}) {
        std::string bad = dir.file("bad.json", json);
        try {
            load_scene(bad, diagnostics);
            ADD_FAILURE() << json;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    }

    const std::string out = (dir.path() / "out.pfm").string();
    auto run = [&](const std::string& flags) {
        return test::run_glint("render " + test::quote(scene) + " --integrator path --width 8 " +
                               "--height 8 --spp 1 -q -o " + test::quote(out) + " " + flags);
    };
    EXPECT_EQ(run("--env " + test::quote((dir.path() / "sky.hdr").string()) +
                  " --env-intensity 0.5 --env-rotation 10")
                  .status,
              0);
    test::CliResult no_map = run("--env-intensity 2");
    EXPECT_EQ(no_map.status, 2);
    EXPECT_NE(no_map.output.find("need --env"), std::string::npos) << no_map.output;
    test::CliResult missing = run("--env nowhere.hdr");
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.output.find("nowhere.hdr"), std::string::npos) << missing.output;
    EXPECT_EQ(run("--background 1,-1,0").status, 2);
}

}  // namespace
}  // namespace glint
