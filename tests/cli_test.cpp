#include <fmt/core.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <stb/stb_image.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "io/image_io.h"
#include "support/cli_run.h"
#include "support/test_support.h"

// End-to-end tests of the glint binary: exit status, messages, output files.

namespace glint {
namespace {

using Result = test::CliResult;
using test::cornell_obj;
using test::kCornellCamera;
using test::quote;
using test::read_bytes;

Result run(const std::string& args) { return test::run_glint(args); }

TEST(Cli, HelpAndVersion) {
    EXPECT_EQ(run("--help").status, 0);
    Result version = run("--version");
    EXPECT_EQ(version.status, 0);
    EXPECT_NE(version.output.find("glint"), std::string::npos);
    Result render_help = run("render --help");
    EXPECT_NE(render_help.output.find("--integrator"), std::string::npos);
}

TEST(Cli, DefaultSceneRenders) {
    test::TempDir dir;
    std::string out = (dir.path() / "default.png").string();
    Result r = run("render --quiet -o " + quote(out) + " --width 64 --height 48");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output, "");  // --quiet means quiet
    int w, h, n;
    unsigned char* data = stbi_load(out.c_str(), &w, &h, &n, 3);
    ASSERT_NE(data, nullptr);
    EXPECT_EQ(w, 64);
    EXPECT_EQ(h, 48);
    stbi_image_free(data);
}

TEST(Cli, CornellBoxNormalsFromObjAndCameraFlags) {
    GLINT_REQUIRE_SHARED();
    test::TempDir dir;
    std::string out = (dir.path() / "n.pfm").string();
    Result r = run("render " + quote(cornell_obj()) + kCornellCamera +
                   " --integrator normals --width 64 --height 64 --quiet -o " + quote(out));
    ASSERT_EQ(r.status, 0) << r.output;
    Image image = read_pfm(out);
    // Every face's normal points into the room: the floor up, the back wall towards the camera,
    // the wall at x = 0 (on the image's right, since the camera looks along +z) towards +x.
    // The outermost pixels see past the open front of the box and stay black.
    auto expect_normal = [&](int x, int y, Color expected, float tolerance) {
        SCOPED_TRACE(std::to_string(x) + "," + std::to_string(y));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.at(x, y)[c], expected[c], tolerance);
    };
    expect_normal(32, 60, Color(0, 1, 0), 1e-6f);   // floor, in front of the blocks
    expect_normal(32, 5, Color(0, -1, 0), 1e-6f);   // ceiling
    expect_normal(58, 32, Color(1, 0, 0), 1e-6f);   // the wall at x = 0
    expect_normal(5, 32, Color(-1, 0, 0), 1e-2f);   // the other wall leans 3.2 mm over 549
    expect_normal(20, 20, Color(0, 0, -1), 1e-6f);  // back wall
    expect_normal(0, 0, Color(0.0f), 0.0f);         // past the box: no hit
}

TEST(Cli, DepthIntoLinearOutputIsInSceneUnits) {
    GLINT_REQUIRE_SHARED();
    test::TempDir dir;
    std::string out = (dir.path() / "d.pfm").string();
    Result r =
        run("render " + quote(cornell_obj()) + kCornellCamera +
            " --integrator depth --filter point --width 64 --height 64 --quiet -o " + quote(out));
    ASSERT_EQ(r.status, 0) << r.output;
    Image image = read_pfm(out);
    // Pixel (20, 20) sees the back wall at z = 559.2, 1359.2 mm ahead of the eye.
    float ndc_x = 2.0f * 20.5f / 64.0f - 1.0f, ndc_y = 1.0f - 2.0f * 20.5f / 64.0f;
    float tan_half = 12.5f / 35.0f;
    Vec3 d = glm::normalize(Vec3(-ndc_x * tan_half, ndc_y * tan_half, 1.0f));
    EXPECT_NEAR(image.at(20, 20).x, 1359.2f / d.z, 0.05f);
}

TEST(Cli, OneAndTwoThreadsWriteIdenticalFiles) {
    test::TempDir dir;
    std::string one = (dir.path() / "1.exr").string(), two = (dir.path() / "2.exr").string();
    ASSERT_EQ(
        run("render --quiet --width 80 --height 60 --spp 3 --threads 1 -o " + quote(one)).status,
        0);
    ASSERT_EQ(
        run("render --quiet --width 80 --height 60 --spp 3 --threads 2 -o " + quote(two)).status,
        0);
    EXPECT_EQ(read_bytes(one), read_bytes(two));
}

// Exposure and tone map are the scene's to choose too (its README picture needs them), and the
// command line overrides them as it does every render setting.
TEST(Cli, ExposureAndToneMapComeFromTheSceneOrTheCommandLine) {
    test::TempDir dir;
    auto scene = [&](const std::string& name, const std::string& extra) {
        return dir.file(name, R"({"render": {"width": 24, "height": 16, "integrator": "raycast")" +
                                  extra + R"(}, "objects": [{"type": "sphere"}],
            "lights": [{"type": "point", "position": [2, 3, 4], "intensity": 40}]})");
    };
    const std::string plain = scene("plain.json", ""),
                      toned = scene("toned.json", R"(, "exposure": 2, "tonemap": "reinhard")");
    auto png = [&](const std::string& file, const std::string& flags, const std::string& out) {
        const std::string path = (dir.path() / out).string();
        Result r = run("render " + quote(file) + flags + " --quiet -o " + quote(path));
        EXPECT_EQ(r.status, 0) << r.output;
        return read_bytes(path);
    };
    const std::string from_scene = png(toned, "", "a.png");
    EXPECT_EQ(from_scene, png(plain, " --exposure 2 --tonemap reinhard", "b.png"));
    EXPECT_NE(from_scene, png(plain, "", "c.png"));
    EXPECT_EQ(png(toned, " --exposure 0 --tonemap clamp", "d.png"), png(plain, "", "e.png"));
}

TEST(Cli, InfoPrintsCountsAndBounds) {
    GLINT_REQUIRE_SHARED();
    Result r = run("info " + quote(cornell_obj()));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("objects:    8"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("triangles:  32"), std::string::npos);
    EXPECT_NE(r.output.find("materials:  4 (1 emissive)"), std::string::npos);
    EXPECT_NE(r.output.find("(0, 0, 0) .. (556, 548.8, 559.2)"), std::string::npos);
}

TEST(Cli, ProgressIsOneLinePerTenPercentWhenNotATerminal) {
    Result r = run("render --width 64 --height 64 -o /dev/null.png");
    // Writing fails (no such folder), but the render before it reports progress.
    EXPECT_NE(r.output.find("render:  50%"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("render: 100%"), std::string::npos);
}

struct BadInput {
    const char* args;
    const char* message;
};

TEST(Cli, BadInputExitsWithStatusTwoAndAMessage) {
    test::TempDir dir;
    std::string truncated =
        dir.file("truncated.json", R"({"objects": [{"type": "sphere", "radius)");
    std::string nan = dir.file("nan.json", R"({"objects": [{"type": "sphere", "radius": NaN}]})");
    std::string wrong_type = dir.file("type.json", R"({"render": {"width": "wide"}})");
    std::string bad_obj = dir.file("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
    std::string unreadable = dir.file("locked.json", "{}");
    std::filesystem::permissions(unreadable, std::filesystem::perms::none);
    std::filesystem::create_directories(dir.path() / "folder.json");
    std::string bad_view = dir.file(
        "view.json", R"({"render": {"integrator": "radiosity", "radiosity": {"view": "x"}}})");
    std::string bad_mlt = dir.file("mlt.json", R"({"render": {"mlt": {"chains": 0}}})");
    std::string unknown_key =
        dir.file("key.json", R"({"render": {"spp": 2, "mlt": {"sigmma": 0.1}}})");
    std::string bad_zone = dir.file(
        "zone.json", R"({"zones": [{"name": "a", "boxes": [{"min": [0, 0, 0], "max": [1, 1, 1]}]}],
        "portals": [{"zones": ["a", "b"], "vertices": [[0, 0, 0], [1, 0, 0], [1, 1, 0]]}]})");
    std::string concave = dir.file(
        "concave.json",
        R"({"anti_portals": [{"vertices": [[0, 0, 0], [2, 0, 0], [1, 0.2, 0], [2, 2, 0], [0, 2, 0]]}]})");
    std::string no_path = dir.file("nopath.json", R"({"objects": []})");
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"render " + quote((dir.path() / "folder.json").string()), "is a directory"},
        {"render " + quote(wrong_type) + " --quiet", "type.json:/render/width"},
        {"render " + quote((dir.path() / "missing.json").string()), "no such file"},
        {"render " + quote(truncated), "truncated.json:1:"},
        {"render " + quote(nan), "nan.json:1:"},
        {"render " + quote(wrong_type), "type.json:/render/width: expected an integer"},
        {"render " + quote(bad_obj), "bad.obj:3: vertex index 7 is out of range"},
        {"render --integrator bogus", "unknown integrator 'bogus'"},
        {"render --width 0", "--width: must be between 1 and 65536, got 0"},
        {"render --width 70000 --height 10", "--width: must be between 1 and 65536"},
        {"render --width 60000 --height 60000", "memory"},
        {"render --spp 0", "--spp: must be between 1 and"},
        {"render --spp many", "--spp: expected an integer, got 'many'"},
        {"render --integrator path --light-samples 4",
         "--light-samples: not used by integrator 'path'"},
        {"render --integrator raster --mlt-sigma 0.1", "--mlt-sigma: not used by integrator"},
        {"render " + quote(unknown_key),
         "key.json:/render/mlt/sigmma: unknown member 'sigmma' (expected one of: "},
        {"render --eye 1,2", "--eye"},
        {"render --fov 200", "--fov"},
        {"render --exposure nan", "--exposure: expected a finite number, got 'nan'"},
        {"render --exposure 1e30", "--exposure: must be between -64 and 64"},
        {"render --tonemap filmic", "unknown tone map 'filmic'"},
        {"render -o out.bmp", "unknown image format"},
        {"render scene.txt", "unknown scene format"},
        {"render --no-such-flag", "no-such-flag"},
        {"render --integrator mlt --mlt-large-step 2", "--mlt-large-step"},
        {"render --integrator mlt --mlt-sigma 0", "--mlt-sigma"},
        {"render --integrator mlt --mlt-chains 0", "--mlt-chains"},
        {"render --integrator mlt --checkpoint-every 1",
         "--checkpoint-every: only the normals, depth, raycast, whitted, path, light and ao "
         "integrators render progressively"},
        {"render --integrator radiosity --resume", "--resume: only the normals"},
        {"render --integrator radiosity --radiosity-view x", "unknown radiosity view 'x'"},
        {"render --integrator radiosity --patch-size -1", "--patch-size"},
        {"render " + quote(bad_view), "view.json:/render/radiosity/view"},
        {"render " + quote(bad_mlt), "mlt.json:/render/mlt/chains"},
        {"render --integrator raster --cull sometimes", "unknown culling 'sometimes'"},
        {"render --integrator path --cull all", "--cull: not used by integrator 'path'"},
        {"render --integrator path --stats", "--stats: only the raster integrator culls"},
        {"render " + quote(bad_zone), "zone.json:/portals/0/zones/1: no zone is called 'b'"},
        {"render " + quote(concave),
         "concave.json:/anti_portals/0/vertices/2: polygon is not convex"},
        {"walk " + quote(no_path), "nopath.json:/camera_path"},
        {"gen-level --rooms 0", "--rooms"},
        {"info", "scene"},
    };
    for (const auto& [args, message] : cases) {
        SCOPED_TRACE(args);
        Result r = run(args);
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    }
    if (::geteuid() != 0) {  // root reads any file
        Result r = run("render " + quote(unreadable));
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.output.find("locked.json"), std::string::npos);
    }
}

// A scene file may be rendered several ways: its keys the chosen method does not read are warned
// about by place, not dropped silently, and the render goes on.
TEST(Cli, SceneFileKeysTheMethodDoesNotReadAreWarnedAbout) {
    test::TempDir dir;
    std::string scene = dir.file("m.json", R"({"render": {"width": 16, "height": 16,
        "integrator": "mlt", "mlt": {"sigma": 0.02}, "shading": "gouraud"},
        "objects": [{"type": "sphere"}]})");
    Result r = run("render " + quote(scene) + " --integrator normals -o " +
                   quote((dir.path() / "m.png").string()));
    EXPECT_EQ(r.status, 0) << r.output;
    // mlt/sigma is for the file's own mlt, which --integrator replaced: no mistake in the file.
    EXPECT_EQ(r.output.find("mlt/sigma"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("m.json:/render/shading: not used by integrator 'normals'"),
              std::string::npos)
        << r.output;
}

TEST(Cli, MissingTextureWarnsAndStillRenders) {
    test::TempDir dir;
    std::string scene = dir.file("tex.json", R"({"render": {"width": 16, "height": 16},
        "materials": {"m": {"base_color_texture": "nowhere.png"}},
        "objects": [{"type": "sphere", "material": "m"}]})");
    Result r = run("render " + quote(scene) + " -o " + quote((dir.path() / "t.png").string()));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("warning:"), std::string::npos);
    EXPECT_NE(r.output.find("nowhere.png"), std::string::npos);
}

// Ctrl-C during a checkpointed path-traced render: it stops after the pass, exits with 130, and
// --resume finishes an image identical to an uninterrupted render of as many passes.
TEST(Cli, InterruptedRenderResumesFromItsCheckpoint) {
    GLINT_REQUIRE_SHARED();
    test::TempDir dir;
    const std::string out = (dir.path() / "cornell.pfm").string(),
                      log = (dir.path() / "log.txt").string(),
                      common = quote(cornell_obj()) + kCornellCamera +
                               " --integrator path --width 48 --height 48 --max-depth 4 --quiet";
    std::string command = "exec " + quote(GLINT_EXE) + " render " + common +
                          " --spp 1000000 --checkpoint-every 0 -o " + quote(out) + " 2> " +
                          quote(log);
    const char* argv[] = {"sh", "-c", command.c_str(), nullptr};
    pid_t pid;
    ASSERT_EQ(posix_spawnp(&pid, "sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
    for (int i = 0; i < 600 && !std::filesystem::exists(out + ".checkpoint"); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a few more passes
    kill(pid, SIGINT);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    std::smatch match;
    std::string message = read_bytes(log);
    ASSERT_TRUE(std::regex_search(message, match, std::regex("interrupted after (\\d+) of")))
        << message;
    const std::string passes = match[1];

    Result resumed = run("render " + common + " --spp " + passes + " --resume -o " + quote(out));
    ASSERT_EQ(resumed.status, 0) << resumed.output;
    std::string fresh = (dir.path() / "fresh.pfm").string();
    Result uninterrupted = run("render " + common + " --spp " + passes + " -o " + quote(fresh));
    ASSERT_EQ(uninterrupted.status, 0) << uninterrupted.output;
    EXPECT_EQ(read_bytes(out), read_bytes(fresh));
}

TEST(Cli, ProgressiveOptionsNeedAProgressiveIntegrator) {
    Result r = run("render --integrator mlt --checkpoint-every 10 --quiet -o /dev/null");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("--checkpoint-every"), std::string::npos);
    Result missing = run("render --integrator path --resume --quiet -o /nonexistent/x.png");
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.output.find("x.png.checkpoint"), std::string::npos);
}

TEST(Cli, EveryShippedSceneRenders) {
    test::TempDir dir;
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(GLINT_SOURCE_DIR "/scenes")) {
        if (entry.path().extension() != ".json") continue;
        ++scenes;
        std::string out = (dir.path() / (entry.path().stem().string() + ".png")).string();
        Result r = run("render " + quote(entry.path().string()) +
                       " --width 24 --height 16 --spp 2 --quiet -o " + quote(out));
        EXPECT_EQ(r.status, 0) << entry.path() << ": " << r.output;
        EXPECT_TRUE(std::filesystem::exists(out)) << entry.path();
    }
    EXPECT_GE(scenes, 3);
}

// gen-level writes a level that loads and depends on the seed; walk culls along its camera path,
// reports every frame (as JSON too) and renders the frames; render --stats reports one frame.
TEST(Cli, GeneratedLevelsWalkAndReportTheirCulling) {
    test::TempDir dir;
    const std::string level = (dir.path() / "level.json").string(),
                      again = (dir.path() / "again.json").string(),
                      other = (dir.path() / "other.json").string();
    ASSERT_EQ(run("gen-level --rooms 14 --seed 4 -o " + quote(level)).status, 0);
    ASSERT_EQ(run("gen-level --rooms 14 --seed 4 -o " + quote(again)).status, 0);
    ASSERT_EQ(run("gen-level --rooms 14 --seed 5 -o " + quote(other)).status, 0);
    auto read = [](const std::string& path) {
        std::ifstream in(path);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(read(level), read(again));
    EXPECT_NE(read(level), read(other));

    const std::string stats = (dir.path() / "walk.json").string();
    const std::string frames = (dir.path() / "frames" / "%02d.png").string();
    Result walk = run("walk " + quote(level) + " --frames 4 --width 32 --height 24 --stats-json " +
                      quote(stats) + " -o " + quote(frames));
    ASSERT_EQ(walk.status, 0) << walk.output;
    EXPECT_NE(walk.output.find("frame 3: "), std::string::npos) << walk.output;
    for (int f = 0; f < 4; ++f)
        EXPECT_TRUE(std::filesystem::exists(dir.path() / "frames" / fmt::format("{:02d}.png", f)));
    nlohmann::json report = nlohmann::json::parse(read(stats));
    ASSERT_EQ(report.size(), 4u);
    EXPECT_GT(report[0]["triangles_drawn"].get<uint64_t>(), 0u);
    EXPECT_TRUE(report[0].contains("portals"));
    EXPECT_EQ(run("walk " + quote(level) + " --frames 2 -o frame.png").status, 2);  // no %d

    Result render = run("render " + quote(level) + " --width 32 --height 24 --stats -o " +
                        quote((dir.path() / "l.png").string()));
    EXPECT_EQ(render.status, 0) << render.output;
    EXPECT_NE(render.output.find("zones visited"), std::string::npos) << render.output;
    EXPECT_NE(render.output.find("occluders  tested"), std::string::npos) << render.output;
}

// gen-level --mesh-only writes the same level without its zones, portals and anti-portals: the
// same objects, and the same picture unculled.
TEST(Cli, MeshOnlyLevelsAreTheLevelWithoutItsVisibility) {
    test::TempDir dir;
    const std::string full = (dir.path() / "full.json").string(),
                      mesh = (dir.path() / "mesh.json").string();
    ASSERT_EQ(run("gen-level --rooms 14 --seed 4 -o " + quote(full)).status, 0);
    Result wrote = run("gen-level --rooms 14 --seed 4 --mesh-only -o " + quote(mesh));
    ASSERT_EQ(wrote.status, 0) << wrote.output;
    EXPECT_NE(wrote.output.find("geometry only"), std::string::npos) << wrote.output;
    auto load = [](const std::string& path) {
        std::ifstream in(path);
        return nlohmann::json::parse(in);
    };
    const nlohmann::json a = load(full), b = load(mesh);
    EXPECT_FALSE(a["zones"].empty());
    EXPECT_FALSE(b.contains("zones") || b.contains("portals") || b.contains("anti_portals"));
    EXPECT_EQ(a["objects"], b["objects"]);
    EXPECT_EQ(a["camera_path"], b["camera_path"]);
    const std::string pa = (dir.path() / "a.pfm").string(), pb = (dir.path() / "b.pfm").string();
    ASSERT_EQ(
        run("render " + quote(full) + " --width 32 --height 24 --cull none -o " + quote(pa)).status,
        0);
    ASSERT_EQ(run("render " + quote(mesh) + " --width 32 --height 24 -o " + quote(pb)).status, 0);
    auto bytes = [](const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(bytes(pa), bytes(pb));
}

// gen-zones writes a level that loads, with zones, portals and anti-portals found in a
// mesh-only level; bad settings and unreadable inputs exit 2 naming what is wrong.
TEST(Cli, GenZonesFindsZonesForAMeshOnlyLevel) {
    test::TempDir dir;
    const std::string mesh = (dir.path() / "mesh.json").string(),
                      zoned = (dir.path() / "zoned.json").string();
    ASSERT_EQ(run("gen-level --rooms 4 --seed 2 --mesh-only -o " + quote(mesh)).status, 0);
    Result found = run("gen-zones " + quote(mesh) + " -o " + quote(zoned));
    ASSERT_EQ(found.status, 0) << found.output;
    std::ifstream in(zoned);
    const nlohmann::json level = nlohmann::json::parse(in);
    EXPECT_GE(level["zones"].size(), 3u);
    EXPECT_FALSE(level["portals"].empty());
    EXPECT_FALSE(level["anti_portals"].empty());
    Result render = run("render " + quote(zoned) + " --width 16 --height 12 -o " +
                        quote((dir.path() / "z.pfm").string()));
    EXPECT_EQ(render.status, 0) << render.output;
    Result voxel = run("gen-zones " + quote(mesh) + " --voxel -1 -o " + quote(zoned));
    EXPECT_EQ(voxel.status, 2);
    EXPECT_NE(voxel.output.find("--voxel"), std::string::npos) << voxel.output;
    Result missing =
        run("gen-zones " + quote((dir.path() / "none.json").string()) + " -o " + quote(zoned));
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.output.find("none.json"), std::string::npos) << missing.output;
}

// A model file is written as a JSON level that loads it by its absolute path; the Cornell box's
// walls are open quads, no solids, so it is one zone, warned about; other formats exit 2.
TEST(Cli, GenZonesWrapsModelFilesAndNamesWhatItCannotRead) {
    GLINT_REQUIRE_SHARED();
    test::TempDir dir;
    const std::string zoned = (dir.path() / "zoned.json").string();
    Result found = run("gen-zones " + quote(cornell_obj()) + " --voxel 20 -o " + quote(zoned));
    ASSERT_EQ(found.status, 0) << found.output;
    EXPECT_NE(found.output.find("do not count as solid"), std::string::npos) << found.output;
    std::ifstream in(zoned);
    const nlohmann::json level = nlohmann::json::parse(in);
    ASSERT_EQ(level["objects"].size(), 1u);
    EXPECT_EQ(level["objects"][0]["type"], "obj");
    EXPECT_TRUE(
        std::filesystem::path(level["objects"][0]["file"].get<std::string>()).is_absolute());
    EXPECT_EQ(level["zones"].size(), 1u);
    Result render = run("render " + quote(zoned) + " --width 16 --height 12 -o " +
                        quote((dir.path() / "z.pfm").string()));
    EXPECT_EQ(render.status, 0) << render.output;
    const std::string ply = (dir.path() / "mesh.ply").string();
    std::ofstream(ply) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 1\n"
                          "property list uchar int vertex_indices\nend_header\n"
                          "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    Result other = run("gen-zones " + quote(ply) + " -o " + quote(zoned));
    EXPECT_EQ(other.status, 2) << other.output;
    EXPECT_NE(other.output.find("mesh.ply"), std::string::npos) << other.output;
}

// mlt and radiosity say how their run went: the normalisation and acceptance, the patches,
// shots and residual.
TEST(Cli, MltAndRadiosityReportTheirRun) {
    test::TempDir dir;
    const std::string out = quote((dir.path() / "r.png").string());
    Result mlt = run(
        "render --integrator mlt --width 16 --height 16 --spp 2 --mlt-bootstrap 2000 -o " + out);
    EXPECT_EQ(mlt.status, 0) << mlt.output;
    EXPECT_NE(mlt.output.find("mlt: normalisation b = "), std::string::npos) << mlt.output;
    EXPECT_NE(mlt.output.find("% accepted"), std::string::npos) << mlt.output;
    Result radiosity =
        run("render --integrator radiosity --width 16 --height 16 --patch-size 200 -o " + out);
    EXPECT_EQ(radiosity.status, 0) << radiosity.output;
    EXPECT_NE(radiosity.output.find(" patches (size 200), "), std::string::npos)
        << radiosity.output;
    EXPECT_NE(radiosity.output.find(" shots, residual "), std::string::npos) << radiosity.output;
}

}  // namespace
}  // namespace glint
