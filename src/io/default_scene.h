#pragma once

namespace glint {

// The text of scenes/default.json, compiled in by CMake so the binary needs no data files.
extern const char* const kDefaultSceneJson;

}  // namespace glint
