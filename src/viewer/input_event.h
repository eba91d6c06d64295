#pragma once

#include <string>
#include <vector>

namespace glint {

// One input the viewer reacts to, in glint's own terms rather than SDL's, so that a session can
// be recorded, replayed without a window and tested.
struct InputEvent {
    enum class Type { kKeyDown, kKeyUp, kMouseMotion, kWheel, kResize, kMinimize, kRestore, kQuit };
    Type type = Type::kKeyDown;
    std::string key;       // keys: SDL's key name, lower case ("w", "f12", "left shift")
    float dx = 0, dy = 0;  // mouse motion in pixels (with `looking`: the look button held), wheel
    bool looking = false;
    int width = 0, height = 0;  // resize: the window's new size in pixels
};

// A recorded session: the events of each frame, at a fixed time step.
struct InputLog {
    double time_step = 1.0 / 60.0;  // seconds of simulated time per frame
    int width = 0, height = 0;      // the window at the start
    int frames = 0;                 // the session ends after this many frames
    struct Entry {
        int frame;
        InputEvent event;
    };
    std::vector<Entry> events;  // by frame
};

// Throws InputError naming the file and the entry for anything malformed.
InputLog read_input_log(const std::string& path);
void write_input_log(const std::string& path, const InputLog& log);

}  // namespace glint
