#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

namespace glint {

// A test level in glint's JSON scene format (`glint gen-level`): a building of `rooms` rooms on
// up to 8 floors of 6 × 3 × 6 m rooms, joined by doorway portals (every room reachable; some
// other doors shut) and by stairwell portals through the floors; walls, floors (with their
// stairwell holes) and pillars carry anti-portals; tables, balls and pillars furnish the rooms.
// Around it an outdoor zone — the air around the building, reaching 1 cm into its outer shell
// and a kilometre out — whose anti-portals are the building's facades, roofs and ground-floor
// slab, the ground, and the insides of a block of large buildings; a row of trees behind them,
// linear fog, and a camera path from outdoors through the entrance, along doorways and up
// stairwells. The same rooms and seed give the same level.
nlohmann::ordered_json generate_level(int rooms, uint64_t seed);

// The same level as geometry only (`glint gen-level --mesh-only`): its objects, lights,
// materials, camera and path without zones, portals or anti-portals — a level as authored in
// a modelling tool, for finding its zones from its geometry.
nlohmann::ordered_json geometry_only(nlohmann::ordered_json level);

}  // namespace glint
