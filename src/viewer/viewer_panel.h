#pragma once

#include "viewer/viewer_session.h"

namespace glint {

// The whole loop's timing, which the session does not see.
struct LoopTiming {
    double frame_ms = 0.0;  // the last frame, input to present
    double fps = 0.0;       // over the last second
    double present_ms = 0.0;
};

// The on-screen panel (Dear ImGui calls, inside a frame): the mode and switches, timing,
// triangles drawn, zones, portals and occluders, objects culled per stage, the camera, and the
// keys. Its figures are the session's, the same CullStats `--stats-json` writes.
void draw_panel(const ViewerSession& session, const LoopTiming& timing);

}  // namespace glint
