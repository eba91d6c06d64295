#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "viewer/input_event.h"
#include "viewer/viewer_session.h"

namespace glint {

// How `glint view` runs: interactively, or (with a replay or screenshots asked for) headless
// at a fixed time step, ending after the replay's frames or the last screenshot.
struct ViewerRun {
    std::optional<InputLog> replay;
    std::optional<std::string> record;  // write the session's input here at the end
    std::vector<std::pair<int, std::string>> screenshots;  // frame → the frame as rendered
    std::vector<std::pair<int, std::string>> captures;     // frame → the window, panel included
    std::optional<std::string> stats_json;  // the culling statistics of every raster frame
    int width = 1280, height = 720;         // the window at the start

    bool headless() const { return replay || !screenshots.empty() || !captures.empty(); }
};

// Opens the window and runs frames until the user quits or the run's frames are done; returns
// the exit status. F12 writes glint-view-N.png (and .exr) and prints its `glint render` line.
int run_viewer(ViewerSession& session, const ViewerRun& run);

}  // namespace glint
