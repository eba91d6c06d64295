#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "support/cli_run.h"
#include "support/test_support.h"

// Hostile input, one reproduction per defect found from outside (issue 13): each must end in a
// clean exit 2 with a message naming the file and place (or the right result), never a crash,
// a hang, a silent success or a wrong image.

namespace glint {
namespace {

using test::quote;
using test::run_glint;

// Exit 2 and a message containing `expected`.
void expect_refused(const test::CliResult& r, const std::string& expected) {
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
}

std::string write(const test::TempDir& dir, const std::string& name, const std::string& text) {
    return dir.file(name, text);
}

TEST(Hardening, CoordinatesBeyondTheRangeAreRefusedBeforeAnyRayIsCast) {
    GLINT_REQUIRE_SHARED();
    test::TempDir dir;
    const std::string out = quote((dir.path() / "h.png").string());
    // Embree asserted on this camera.
    expect_refused(
        run_glint("render " + quote(test::cornell_obj()) +
                  " --eye 1e18,273,-800 --look-at 278,273,0 --width 8 --height 8 -o " + out),
        "camera: the eye (1e+18, 273, -800) is not finite or lies beyond");
    for (const char* accel : {"embree", "bvh"})
        expect_refused(run_glint("render " + quote(test::cornell_obj()) + " --accel " + accel +
                                 " --integrator raycast --eye 0,0,-5e9 --look-at 0,0,0 --width 8 "
                                 "--height 8 -o " +
                                 out),
                       "lies beyond ±1e9");
    const std::string far_sphere = write(dir, "far.json", R"({
        "camera": {"eye": [0, 0, -5], "look_at": [0, 0, 0]},
        "objects": [{"type": "sphere", "center": [3e9, 0, 0], "radius": 1}]})");
    expect_refused(run_glint("render " + quote(far_sphere) + " --width 8 --height 8 -o " + out),
                   "object 'sphere': the extent");
}

TEST(Hardening, DeeplyNestedJsonIsRefusedBeforeAnyParserRecurses) {
    test::TempDir dir;
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    // tinygltf overflowed its stack on this.
    const std::string gltf =
        write(dir, "d.gltf", R"({"asset":{"version":"2.0"},"extras":)" + deep + "}");
    expect_refused(run_glint("info " + quote(gltf)), "d.gltf:1:292: JSON nested deeper than 256");
    const std::string scene = write(dir, "d.json", R"({"objects": [], "extras": )" + deep + "}");
    expect_refused(run_glint("info " + quote(scene)), "JSON nested deeper than 256");
    // Brackets inside strings do not count.
    const std::string quoted =
        write(dir, "q.json",
              R"({"objects": [{"type": "sphere", "name": ")" + std::string(300, '[') + R"("}]})");
    EXPECT_EQ(run_glint("info " + quote(quoted)).status, 0);
}

TEST(Hardening, AMemberGivenTwiceIsRefusedWithItsObject) {
    test::TempDir dir;
    expect_refused(
        run_glint("info " + quote(write(dir, "dup.json", R"({"render":{"width":10,"width":20}})"))),
        "dup.json:/render: member 'width' given twice");
    expect_refused(run_glint("info " + quote(write(dir, "dup2.json", R"({"objects": [
        {"type": "sphere"}, {"type": "sphere", "radius": 1, "radius": 2}]})"))),
                   "dup2.json:/objects/1: member 'radius' given twice");
}

TEST(Hardening, OutputsThatCannotBeWrittenAreErrorsNotSuccesses) {
    test::TempDir dir;
    const std::filesystem::path full = dir.path() / "f.png";
    std::filesystem::create_symlink("/dev/full", full);
    for (const char* name : {"f.png"})
        expect_refused(
            run_glint("render --width 16 --height 16 -o " + quote((dir.path() / name).string())),
            "exists and is not a regular file");
    // A write that fails half-way (here: past a file-size limit) is reported and leaves no file.
    const std::string big = (dir.path() / "big.pfm").string();
    expect_refused(run_glint("render --width 256 --height 256 -o " + quote(big), "ulimit -f 8"),
                   "big.pfm: cannot write: File too large");
    EXPECT_FALSE(std::filesystem::exists(big));
    for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
        EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
    const std::string stats = (dir.path() / "s.json").string();
    std::filesystem::create_symlink("/dev/full", stats);
    expect_refused(run_glint("gen-level --rooms 2 -o " + quote(stats)),
                   "exists and is not a regular file");
}

TEST(Hardening, OutputsAreCheckedBeforeTheRender) {
    test::TempDir dir;
    const auto started = std::chrono::steady_clock::now();
    // A render of hours: refused at once.
    const std::string long_render = " --integrator path --spp 1000000 --width 512 --height 512";
    expect_refused(
        run_glint("render" + long_render + " -o " + quote((dir.path() / "out.tiff").string())),
        "unknown image format '.tiff'");
    const std::string blocked = write(dir, "afile", "");
    expect_refused(run_glint("render" + long_render + " -o " + quote(blocked + "/out.png")),
                   "cannot create the folder");
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(20));
    // One rule for render and walk: missing folders are created.
    const std::string nested = (dir.path() / "a" / "b" / "out.png").string();
    EXPECT_EQ(run_glint("render --width 8 --height 8 -q -o " + quote(nested)).status, 0);
    EXPECT_TRUE(std::filesystem::exists(nested));
    const std::string level = (dir.path() / "l.json").string();
    ASSERT_EQ(run_glint("gen-level --rooms 2 -o " + quote(level)).status, 0);
    expect_refused(
        run_glint("walk " + quote(level) + " --frames 1 -q -o " + quote(blocked + "/f%04d.png")),
        "cannot create the folder");
    // A pattern that would write a billion-digit name.
    expect_refused(run_glint("walk " + quote(level) + " --frames 1 -q -o " +
                             quote((dir.path() / "w/f%0999999999d.png").string())),
                   "a width of at most 9");
}

TEST(Hardening, NonRegularFilesAreRefusedBeforeTheyAreRead) {
    test::TempDir dir;
    const std::filesystem::path zero = dir.path() / "z.json";
    std::filesystem::create_symlink("/dev/zero", zero);
    expect_refused(run_glint("info " + quote(zero.string())), "is not a regular file");
    const std::string fifo = (dir.path() / "fifo.obj").string();
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    expect_refused(run_glint("info " + quote(fifo)), "fifo.obj: is not a regular file");
    // Named from a scene file, and as a checkpoint.
    const std::string scene = write(dir, "s.json", R"({"objects": [
        {"type": "obj", "file": "fifo.obj"}]})");
    expect_refused(run_glint("info " + quote(scene)), "fifo.obj: is not a regular file");
    const std::string out = (dir.path() / "r.pfm").string();
    ASSERT_EQ(mkfifo((out + ".checkpoint").c_str(), 0600), 0);
    expect_refused(run_glint("render --integrator path --spp 2 --width 8 --height 8 --resume -o " +
                             quote(out)),
                   "r.pfm.checkpoint: exists and is not a regular file");
}

TEST(Hardening, ObjIndicesOutOfRangeAreErrorsWithTheLine) {
    test::TempDir dir;
    const std::string wrapped =
        write(dir, "w.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 2 4294967299\n");
    expect_refused(run_glint("info " + quote(wrapped)),
                   "w.obj:5: vertex index 4294967299 is out of range (the file has 4)");
    expect_refused(run_glint("info " + quote(write(dir, "n.obj", "v 0 0 0\nf 1 -2 1\n"))),
                   "n.obj:2: vertex index -2 is out of range (1 before this line)");
    expect_refused(run_glint("info " + quote(write(dir, "t.obj",
                                                   "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n"))),
                   "texture coordinate index 1 is out of range (the file has 0)");
    // Relative and forward references that exist are fine.
    EXPECT_EQ(run_glint("info " + quote(write(dir, "ok.obj",
                                              "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                              "f -3 -2 -1\n")))
                  .status,
              0);
}

// AddressSanitizer reserves terabytes of address space and cannot run under ulimit -v.
#if !defined(__SANITIZE_ADDRESS__)
TEST(Hardening, OutOfMemoryIsExitTwoWithWhatWasBeingDone) {
    test::TempDir dir;
    const std::string level = (dir.path() / "l.json").string();
    ASSERT_EQ(run_glint("gen-level --rooms 8000 -o " + quote(level)).status, 0);
    // The JSON document would not fit: refused before parsing (nlohmann cannot unwind out of
    // memory: it aborted here before).
    expect_refused(run_glint("info " + quote(level), "ulimit -v 250000"),
                   "out of memory while parsing its JSON");
    // An image that the limit cannot hold.
    expect_refused(run_glint("render --width 16384 --height 16384 -o " +
                                 quote((dir.path() / "big.png").string()),
                             "ulimit -v 2000000"),
                   "out of memory while rendering");
}
#endif

TEST(Hardening, AGltfAccessorCannotAskForMoreThanTheFileJustifies) {
    test::TempDir dir;
    // 385 bytes that asked for 51 GB (count 1e8: 3.1 GB, loaded).
    for (const char* count : {"4294967295", "100000000"}) {
        const std::string gltf =
            write(dir, std::string("big") + count + ".gltf",
                  std::string(R"({"asset":{"version":"2.0"},
            "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
            "nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}],"scene":0,
            "accessors":[{"componentType":5126,"count":)") +
                      count + R"(,"type":"VEC3","min":[0,0,0],"max":[0,0,0]}]})");
        expect_refused(run_glint("info " + quote(gltf)),
                       "accessors[0]: count " + std::string(count) + " without a bufferView");
    }
}

TEST(Hardening, MessagesAreOneShortLineNamingThePath) {
    test::TempDir dir;
    // A 5 MB value is not echoed whole.
    const std::string huge = write(
        dir, "huge.json", R"({"objects": [{"type": ")" + std::string(5 << 20, 'x') + R"("}]})");
    const test::CliResult r = run_glint("info " + quote(huge));
    expect_refused(r, "huge.json:/objects/0/type: unknown object type 'xxx");
    EXPECT_LT(r.output.size(), 1000u);
    EXPECT_NE(r.output.find("more bytes)"), std::string::npos) << r.output;
    // A folder named as an object file.
    std::filesystem::create_directory(dir.path() / "model.obj");
    const std::string scene = write(dir, "s.json", R"({"objects": [
        {"type": "obj", "file": "model.obj"}]})");
    expect_refused(run_glint("info " + quote(scene)), "model.obj: is a directory, not a file");
}

// Control characters (a terminal's escape sequences) and bytes that are not UTF-8, from a file,
// reach the terminal escaped: in errors and in warnings alike.
TEST(Hardening, MessagesEchoingAFileAreEscapedToPrintableUtf8) {
    test::TempDir dir;
    auto expect_printable = [](const test::CliResult& r) {
        for (char c : r.output)
            EXPECT_TRUE(c == '\n' || uint8_t(c) >= 0x20) << int(c) << " in " << r.output;
        EXPECT_EQ(r.output.find('\xff'), std::string::npos) << r.output;
    };
    const std::string gltf =
        write(dir, "evil.gltf",
              "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":4,"
              "\"uri\":\"\\u001b[2J.bin\"}]}");
    test::CliResult r = run_glint("info " + quote(gltf));
    expect_refused(r, "buffers[0].uri: no file '\\x1b[2J.bin' beside the glTF");
    expect_printable(r);
    const std::string broken = write(dir, "broken.json", "{\"objects\": [\xff]}");
    r = run_glint("info " + quote(broken));
    expect_refused(r, "broken.json:1:14: invalid JSON");
    expect_printable(r);
    const std::string warned = write(dir, "warned.gltf",
                                     "{\"asset\":{\"version\":\"2.0\"},"
                                     "\"extensionsUsed\":[\"EXT_\\u0007\"]}");
    r = run_glint("info " + quote(warned));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("EXT_\\x07"), std::string::npos) << r.output;
    expect_printable(r);
    const std::string obj =
        write(dir, "names.obj", "mtllib \x1b\xfe.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    r = run_glint("info " + quote(obj));
    EXPECT_NE(r.output.find("\\x1b\\xfe.mtl"), std::string::npos) << r.output;
    expect_printable(r);
}

// One range per option, the same from the command line and the scene file; the largest value
// allowed must itself be safe: 1,024 bounces between two facing mirrors, in both builds.
TEST(Hardening, OptionsHaveOneRangeAndItsLimitIsSafe) {
    test::TempDir dir;
    const std::string mirrors = write(dir, "mirrors.json", R"({
        "render": {"width": 8, "height": 8, "integrator": "whitted"},
        "camera": {"eye": [0, 0, 0.5], "look_at": [0, 0, -1], "fov": 10},
        "materials": {"mirror": {"base_color": [0, 0, 0], "reflectivity": 1}},
        "lights": [{"type": "point", "position": [0, 0, 0], "intensity": 1}],
        "objects": [
            {"type": "plane", "point": [0, 0, -1], "normal": [0, 0, 1], "material": "mirror"},
            {"type": "plane", "point": [0, 0, 1], "normal": [0, 0, -1], "material": "mirror"}]})");
    const std::string out = quote((dir.path() / "m.pfm").string());
    expect_refused(run_glint("render " + quote(mirrors) + " --max-depth 100000000 -o " + out),
                   "--max-depth: must be between 0 and 1024, got 100000000");
    EXPECT_EQ(run_glint("render " + quote(mirrors) + " --max-depth 1024 -q -o " + out).status, 0);
    const std::string deep = write(dir, "deep.json", R"({"render": {"max_depth": 1025}})");
    expect_refused(run_glint("render " + quote(deep) + " -o " + out),
                   "deep.json:/render/max_depth: must be between 0 and 1024");
    expect_refused(run_glint("render --integrator mlt --mlt-chains 2147483647 -o " + out),
                   "--mlt-chains: must be between 1 and 16777216");
}

TEST(Hardening, ATinyPatchSizeIsRefusedNotWrappedRound) {
    GLINT_REQUIRE_SHARED();
    test::TempDir dir;
    expect_refused(run_glint("render " + quote(test::cornell_obj()) +
                             " --integrator radiosity --patch-size 1e-30 --width 8 --height 8 -o " +
                             quote((dir.path() / "r.png").string())),
                   "a patch size of 1e-30 makes more than 100000 patches");
}

TEST(Hardening, DamagedCheckpointsAreRefused) {
    test::TempDir dir;
    const std::string out = (dir.path() / "c.pfm").string(), checkpoint = out + ".checkpoint";
    const std::string job =
        "render --integrator path --width 32 --height 32 --quiet -o " + quote(out);
    ASSERT_EQ(run_glint(job + " --spp 2 --checkpoint-every 0").status, 0);
    const std::string good = test::read_bytes(checkpoint);
    ASSERT_GT(good.size(), 64u);
    auto resume_with = [&](std::string bytes) {
        std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << bytes;
        return run_glint(job + " --spp 4 --resume");
    };
    EXPECT_EQ(resume_with(good).status, 0);
    // Width and height swapped (32×32 → 64×16 once read as such), the fingerprint intact.
    std::string resized = good;
    const int32_t wide = 64, low = 16;
    std::memcpy(resized.data() + 16, &wide, 4);
    std::memcpy(resized.data() + 20, &low, 4);
    expect_refused(resume_with(resized), "damaged film (checksum mismatch)");
    // Bytes 16–27 changed, and one bit of the sums.
    std::string changed = good;
    for (size_t i = 16; i < 28; ++i) changed[i] = char(changed[i] ^ 0x5a);
    expect_refused(resume_with(changed), "damaged film");
    std::string flipped = good;
    flipped[flipped.size() / 2] = char(flipped[flipped.size() / 2] ^ 1);
    expect_refused(resume_with(flipped), "damaged film (checksum mismatch)");
    expect_refused(resume_with(good.substr(0, good.size() - 8)), "damaged film");
}

// Every method that can run for long (all but raster) stops on SIGTERM at the end of its pass,
// round or shot, writes the image so far and exits 130.
TEST(Hardening, ALongRenderStoppedWithoutCheckpointsWritesItsImageAndExits130) {
    for (const char* method : {"path --spp 1000000", "light --spp 1000000", "mlt --spp 100000",
                               "radiosity --patch-size 10"}) {
        SCOPED_TRACE(method);
        test::TempDir dir;
        const std::string out = (dir.path() / "p.pfm").string(),
                          log = (dir.path() / "log").string();
        const std::string command = "exec " + quote(GLINT_EXE) + " render --integrator " + method +
                                    " --width 32 --height 32 --quiet -o " + quote(out) + " 2> " +
                                    quote(log);
        const char* argv[] = {"sh", "-c", command.c_str(), nullptr};
        pid_t pid;
        ASSERT_EQ(posix_spawnp(&pid, "sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(1500));
        kill(pid, SIGTERM);
        int status = 0;
        ASSERT_EQ(waitpid(pid, &status, 0), pid);
        ASSERT_TRUE(WIFEXITED(status));
        EXPECT_EQ(WEXITSTATUS(status), 130);
        EXPECT_NE(test::read_bytes(log).find("interrupted after"), std::string::npos);
        EXPECT_TRUE(std::filesystem::exists(out));
    }
}

}  // namespace
}  // namespace glint
