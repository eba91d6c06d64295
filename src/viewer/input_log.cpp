#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_writer.h"
#include "core/named_values.h"
#include "io/file_reader.h"
#include "io/json_value.h"
#include "viewer/input_event.h"

namespace glint {

namespace {

constexpr NamedValue<InputEvent::Type> kEventTypeNames[] = {
    {"key_down", InputEvent::Type::kKeyDown},  {"key_up", InputEvent::Type::kKeyUp},
    {"mouse", InputEvent::Type::kMouseMotion}, {"wheel", InputEvent::Type::kWheel},
    {"resize", InputEvent::Type::kResize},     {"minimize", InputEvent::Type::kMinimize},
    {"restore", InputEvent::Type::kRestore},   {"quit", InputEvent::Type::kQuit}};

constexpr int kMaxSide = 16384;  // a window side

}  // namespace

InputLog read_input_log(const std::string& path) {
    const nlohmann::json root = parse_json(read_file(path), path);
    const JsonValue log(root, path);
    log.only_keys({"time_step", "width", "height", "frames", "events"});
    InputLog out;
    if (const std::optional<JsonValue> step = log.find("time_step")) {
        if (!step->raw().is_number()) step->fail("must be a number of seconds");
        out.time_step = step->raw().get<double>();
        if (!(out.time_step > 0.0 && out.time_step <= 1.0))
            step->fail("must be more than 0 and at most 1 second");
    }
    out.width = int(log.at("width").as_integer(1, kMaxSide));
    out.height = int(log.at("height").as_integer(1, kMaxSide));
    out.frames = int(log.at("frames").as_integer(1, 10'000'000));
    const JsonValue events = log.at("events");
    int last_frame = 0;
    for (size_t i = 0; i < events.size(); ++i) {
        const JsonValue e = events.at(i);
        e.only_keys({"frame", "type", "key", "dx", "dy", "look", "width", "height"});
        InputLog::Entry entry{int(e.at("frame").as_integer(0, out.frames - 1)), {}};
        if (entry.frame < last_frame) e.at("frame").fail("events must be in frame order");
        last_frame = entry.frame;
        InputEvent& ev = entry.event;
        ev.type = parse_named(kEventTypeNames, e.at("type").as_string(), "event type", path,
                              e.pointer() + "/type");
        switch (ev.type) {
            case InputEvent::Type::kKeyDown:
            case InputEvent::Type::kKeyUp:
                ev.key = e.at("key").as_string();
                break;
            case InputEvent::Type::kMouseMotion:
            case InputEvent::Type::kWheel:
                ev.dx = e.get_float("dx", 0.0f);
                ev.dy = e.get_float("dy", 0.0f);
                ev.looking = e.get_bool("look", false);
                break;
            case InputEvent::Type::kResize:
                // A minimised window may report a zero size: kept, never rendered at.
                ev.width = int(e.at("width").as_integer(0, kMaxSide));
                ev.height = int(e.at("height").as_integer(0, kMaxSide));
                break;
            default:
                break;
        }
        out.events.push_back(entry);
    }
    return out;
}

void write_input_log(const std::string& path, const InputLog& log) {
    nlohmann::json events = nlohmann::json::array();
    for (const InputLog::Entry& entry : log.events) {
        const InputEvent& ev = entry.event;
        nlohmann::json e = {{"frame", entry.frame}, {"type", name_of(kEventTypeNames, ev.type)}};
        switch (ev.type) {
            case InputEvent::Type::kKeyDown:
            case InputEvent::Type::kKeyUp:
                e["key"] = ev.key;
                break;
            case InputEvent::Type::kMouseMotion:
            case InputEvent::Type::kWheel:
                e["dx"] = ev.dx;
                e["dy"] = ev.dy;
                if (ev.looking) e["look"] = true;
                break;
            case InputEvent::Type::kResize:
                e["width"] = ev.width;
                e["height"] = ev.height;
                break;
            default:
                break;
        }
        events.push_back(e);
    }
    const nlohmann::json root = {{"time_step", log.time_step},
                                 {"width", log.width},
                                 {"height", log.height},
                                 {"frames", log.frames},
                                 {"events", events}};
    write_file(path, root.dump(1) + '\n');
}

}  // namespace glint
