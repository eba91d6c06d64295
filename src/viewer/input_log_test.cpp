#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_support.h"
#include "viewer/input_event.h"

namespace glint {
namespace {

TEST(InputLog, RoundTripsEveryKindOfEvent) {
    test::TempDir dir;
    InputLog log{0.02, 320, 200, 9, {}};
    using Type = InputEvent::Type;
    log.events = {{0, {.type = Type::kKeyDown, .key = "left shift"}},
                  {1, {.type = Type::kMouseMotion, .dx = 3.5f, .dy = -2.0f, .looking = true}},
                  {1, {.type = Type::kWheel, .dy = -1.0f}},
                  {4, {.type = Type::kResize, .width = 0, .height = 0}},
                  {5, {.type = Type::kMinimize}},
                  {6, {.type = Type::kRestore}},
                  {7, {.type = Type::kKeyUp, .key = "left shift"}},
                  {8, {.type = Type::kQuit}}};
    const std::string path = (dir.path() / "events.json").string();
    write_input_log(path, log);
    const InputLog back = read_input_log(path);
    EXPECT_EQ(back.time_step, 0.02);
    EXPECT_EQ(back.width, 320);
    EXPECT_EQ(back.frames, 9);
    ASSERT_EQ(back.events.size(), log.events.size());
    for (size_t i = 0; i < log.events.size(); ++i) {
        const InputEvent& a = log.events[i].event;
        const InputEvent& b = back.events[i].event;
        EXPECT_EQ(back.events[i].frame, log.events[i].frame);
        EXPECT_EQ(a.type, b.type);
        EXPECT_EQ(a.key, b.key);
        EXPECT_EQ(a.dx, b.dx);
        EXPECT_EQ(a.dy, b.dy);
        EXPECT_EQ(a.looking, b.looking);
        EXPECT_EQ(a.width, b.width);
    }
}

TEST(InputLog, MalformedLogsNameTheirPlace) {
    test::TempDir dir;
    const auto error_of = [&](const std::string& text) {
        try {
            read_input_log(dir.file("log.json", text));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    const std::string head = R"({"width": 64, "height": 64, "frames": 10, "events": )";
    EXPECT_NE(error_of(head + R"([{"frame": 3, "type": "key_down", "key": "w"},
                                  {"frame": 2, "type": "key_up", "key": "w"}]})")
                  .find("/events/1/frame"),
              std::string::npos);
    EXPECT_NE(error_of(head + R"([{"frame": 10, "type": "quit"}]})").find("/events/0/frame"),
              std::string::npos);
    EXPECT_NE(error_of(head + R"([{"frame": 0, "type": "jump"}]})").find("jump"),
              std::string::npos);
    EXPECT_NE(error_of(head + R"([{"frame": 0, "type": "key_down"}]})").find("key"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"width": 64, "height": 64, "events": []})").find("frames"),
              std::string::npos);
    EXPECT_NE(error_of(head + "[").find("log.json"), std::string::npos);
}

}  // namespace
}  // namespace glint
