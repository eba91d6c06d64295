// `glint view` run headless, as CI runs it: replayed input, screenshots and window captures
// against `glint render` of the command lines the viewer prints.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

#include "io/image_io.h"
#include "support/cli_run.h"
#include "support/test_support.h"

namespace glint::test {
namespace {

// SDL draws into memory (its dummy driver), whatever display the machine running the tests has.
constexpr const char* kHeadless = "export SDL_VIDEODRIVER=dummy";

struct ViewerRun {
    CliResult result;
    std::vector<std::string> commands;  // the `glint render` lines it printed
};

ViewerRun view(const std::string& args) {
    ViewerRun run{run_glint("view " + args, kHeadless), {}};
    std::istringstream lines(run.result.output);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("glint render ", 0) == 0) run.commands.push_back(line);
    return run;
}

// Runs a printed command with its output (the last word) sent to `out` instead.
CliResult rerun(const std::string& command, const std::string& out, const std::string& more = "") {
    const size_t o = command.rfind(" -o ");
    return run_glint(command.substr(std::string("glint ").size(), o - 6) + more + " -q -o " +
                     quote(out));
}

std::pair<int, int> png_size(const std::string& path) {
    const std::string bytes = read_bytes(path);
    const auto be32 = [&](size_t at) {
        return int(uint8_t(bytes[at])) << 24 | int(uint8_t(bytes[at + 1])) << 16 |
               int(uint8_t(bytes[at + 2])) << 8 | int(uint8_t(bytes[at + 3]));
    };
    return bytes.size() > 24 ? std::pair{be32(16), be32(20)} : std::pair{0, 0};
}

class ViewerCli : public ::testing::Test {
  protected:
    void SetUp() override {
        level_ = (dir_.path() / "level.json").string();
        ASSERT_EQ(run_glint("gen-level --rooms 10 --seed 3 -o " + quote(level_)).status, 0);
    }
    std::string path(const std::string& name) const { return (dir_.path() / name).string(); }
    std::string events(const std::string& list, int frames, int width = 192, int height = 108) {
        return dir_.file("events.json", "{\"width\": " + std::to_string(width) +
                                            ", \"height\": " + std::to_string(height) +
                                            ", \"frames\": " + std::to_string(frames) +
                                            ", \"events\": [" + list + "]}");
    }
    TempDir dir_;
    std::string level_;
};

TEST_F(ViewerCli, ReplayedScreenshotsEqualGlintRenderOfThePrintedCommand) {
    const std::string replay = events(R"(
        {"frame": 1, "type": "key_down", "key": "w"},
        {"frame": 2, "type": "mouse", "dx": 30, "dy": 12, "look": true},
        {"frame": 8, "type": "key_up", "key": "w"},
        {"frame": 9, "type": "key_down", "key": "c"},
        {"frame": 10, "type": "key_down", "key": "c"},
        {"frame": 11, "type": "key_down", "key": "o"},
        {"frame": 13, "type": "key_down", "key": "5"},
        {"frame": 20, "type": "key_down", "key": "f"},
        {"frame": 21, "type": "key_down", "key": "2"},
        {"frame": 22, "type": "key_down", "key": "v"},
        {"frame": 23, "type": "key_down", "key": "-"})",
                                      25);
    const std::vector<std::string> shots = {path("start.png"), path("moved.png"),
                                            path("raycast.png"), path("gouraud.png")};
    const ViewerRun run =
        view(quote(level_) + " --replay " + quote(replay) +
             " --screenshot-at 0:" + quote(shots[0]) + " --screenshot-at 12:" + quote(shots[1]) +
             " --screenshot-at 19:" + quote(shots[2]) + " --screenshot-at 24:" + quote(shots[3]));
    ASSERT_EQ(run.result.status, 0) << run.result.output;
    ASSERT_EQ(run.commands.size(), shots.size()) << run.result.output;
    EXPECT_EQ(run.commands[0].find("--eye"), std::string::npos) << "the scene's own camera";
    EXPECT_NE(run.commands[1].find("--cull frustum --overlay"), std::string::npos);
    EXPECT_NE(run.commands[2].find("--integrator raycast --spp 7"), std::string::npos);
    EXPECT_NE(run.commands[3].find("--shading gouraud"), std::string::npos);
    EXPECT_NE(run.commands[3].find("--no-fog"), std::string::npos);
    EXPECT_NE(run.commands[3].find("--width 144 --height 81"), std::string::npos);
    for (size_t i = 0; i < shots.size(); ++i) {
        const std::string reference = path("reference.png");
        const CliResult again = rerun(run.commands[i], reference);
        ASSERT_EQ(again.status, 0) << run.commands[i] << "\n" << again.output;
        EXPECT_EQ(read_bytes(shots[i]), read_bytes(reference)) << run.commands[i];
    }
    // Radiance screenshots come with their linear values.
    EXPECT_TRUE(std::filesystem::exists(path("raycast.exr")));
}

TEST_F(ViewerCli, PanelStatisticsAreThoseOfGlintRenderForTheFrame) {
    const std::string replay = events(R"(
        {"frame": 0, "type": "key_down", "key": "w"},
        {"frame": 6, "type": "key_up", "key": "w"},
        {"frame": 6, "type": "mouse", "dx": -50, "look": true})",
                                      8);
    const std::string stats = path("view-stats.json");
    const ViewerRun run = view(quote(level_) + " --replay " + quote(replay) + " --stats-json " +
                               quote(stats) + " --screenshot-at 7:" + quote(path("shot.png")));
    ASSERT_EQ(run.result.status, 0) << run.result.output;
    ASSERT_EQ(run.commands.size(), 1u);
    const std::string render_stats = path("render-stats.json");
    ASSERT_EQ(rerun(run.commands[0], path("r.png"), " --stats-json " + quote(render_stats)).status,
              0);
    nlohmann::json viewed = nlohmann::json::parse(read_bytes(stats));
    nlohmann::json rendered = nlohmann::json::parse(read_bytes(render_stats));
    ASSERT_EQ(viewed.size(), 8u);
    nlohmann::json frame = viewed[7], single = rendered[0];
    EXPECT_EQ(frame["frame"], 7);
    for (nlohmann::json* j : {&frame, &single}) {
        j->erase("milliseconds");
        j->erase("frame");
    }
    EXPECT_EQ(frame, single);
    EXPECT_GT(frame["portals_traversed"].get<int>(), 0);
}

TEST_F(ViewerCli, TheWindowCaptureShowsThePanelOverTheFrame) {
    const std::string shot = path("frame.png"), window = path("window.png");
    const ViewerRun run =
        view(quote(level_) + " --width 640 --height 480 --screenshot-at 1:" + quote(shot) +
             " --capture-at 1:" + quote(window));
    ASSERT_EQ(run.result.status, 0) << run.result.output;
    EXPECT_EQ(png_size(window), (std::pair{640, 480}));
    const auto read = [](const std::string& p) { return read_texture(p, false); };
    const Texture frame = read(shot), captured = read(window);
    ASSERT_EQ(frame.width, captured.width);
    int panel = 0, elsewhere = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const bool same = frame.texel(x, y) == captured.texel(x, y);
            if (x < 60 && y < 40) panel += !same;
            if (x > 480 && y > 360) elsewhere += !same;  // beyond the panel
        }
    EXPECT_GT(panel, 100) << "the panel's corner";
    EXPECT_EQ(elsewhere, 0) << "the frame shows through unscaled";
}

TEST_F(ViewerCli, ResizeMinimiseAndZeroSizedWindowsKeepGoing) {
    const std::string replay = events(R"(
        {"frame": 1, "type": "resize", "width": 0, "height": 0},
        {"frame": 2, "type": "minimize"},
        {"frame": 4, "type": "restore"},
        {"frame": 5, "type": "resize", "width": 100, "height": 40})",
                                      7);
    const std::string shot = path("after.png"), stats = path("stats.json");
    const ViewerRun run = view(quote(level_) + " --replay " + quote(replay) + " --stats-json " +
                               quote(stats) + " --screenshot-at 6:" + quote(shot));
    ASSERT_EQ(run.result.status, 0) << run.result.output;
    EXPECT_EQ(png_size(shot), (std::pair{100, 40}));
    std::vector<int> drawn;
    for (const nlohmann::json& f : nlohmann::json::parse(read_bytes(stats)))
        drawn.push_back(f["frame"]);
    EXPECT_EQ(drawn, (std::vector<int>{0, 1, 4, 5, 6})) << "minimised frames are not drawn";
}

TEST_F(ViewerCli, RecordingAReplayWritesTheEventsItReplayed) {
    const std::string replay = events(R"(
        {"frame": 0, "type": "key_down", "key": "w"},
        {"frame": 3, "type": "mouse", "dx": 1.5, "dy": -2, "look": true},
        {"frame": 4, "type": "key_up", "key": "w"},
        {"frame": 5, "type": "quit"})",
                                      9);
    const std::string recorded = path("recorded.json");
    const ViewerRun run =
        view(quote(level_) + " --replay " + quote(replay) + " --record " + quote(recorded));
    ASSERT_EQ(run.result.status, 0) << run.result.output;
    nlohmann::json a = nlohmann::json::parse(read_bytes(replay));
    nlohmann::json b = nlohmann::json::parse(read_bytes(recorded));
    EXPECT_EQ(b["frames"], 6) << "the quit ends it";
    EXPECT_EQ(b["events"], a["events"]);
    EXPECT_EQ(b["width"], 192);
}

TEST_F(ViewerCli, WithoutADisplayItSaysSoAndExits2) {
    const CliResult r =
        run_glint("view " + quote(level_), "unset DISPLAY WAYLAND_DISPLAY SDL_VIDEODRIVER");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
}

TEST_F(ViewerCli, BadScenesReplaysAndFlagsAreRefusedBeforeAWindowOpens) {
    const auto refused = [&](const std::string& args, const std::string& names) {
        const CliResult r = run_glint("view " + args, kHeadless);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(names), std::string::npos) << args << "\n" << r.output;
    };
    refused(quote(path("missing.json")) + " --screenshot-at 0:x.png", "missing.json");
    refused(quote(level_) + " --replay " + quote(dir_.file("bad.json", "{\"width\": 1")),
            "bad.json");
    refused(quote(level_) + " --screenshot-at x.png", "--screenshot-at");
    refused(quote(level_) + " --screenshot-at 0:" + quote(path("x.txt")), "x.txt");
    refused(quote(level_) + " --integrator path --cull all --screenshot-at 0:x.png", "--cull");
}

}  // namespace
}  // namespace glint::test
