#pragma once

#include "io/json_value.h"
#include "scene/visibility_level.h"

namespace glint {

// The "zones", "portals", "anti_portals" and "camera_path" members of a JSON scene (documented
// in docs/scene-format.md, "Levels"). Portals name their zones, which must exist; every polygon
// must be convex and planar.
void read_zones(const JsonValue& zones, VisibilityLevel& level);
void read_portals(const JsonValue& portals, VisibilityLevel& level);
void read_anti_portals(const JsonValue& anti_portals, VisibilityLevel& level);
void read_camera_path(const JsonValue& path, VisibilityLevel& level);

// The zones, portals and anti-portals of a level as the members that read_zones,
// read_portals and read_anti_portals accept (portals name their zones).
nlohmann::ordered_json visibility_json(const VisibilityLevel& level);

}  // namespace glint
