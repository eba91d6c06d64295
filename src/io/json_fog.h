#pragma once

#include <string>

#include "io/json_value.h"
#include "scene/fog_settings.h"

namespace glint {

// The "fog" member of a JSON scene (documented in docs/scene-format.md).
FogSettings read_fog(const JsonValue& value);
// "vertex", "coordinate" or "pixel"; throws InputError naming `place` for anything else.
FogEvaluation parse_fog_evaluation(const std::string& name, const std::string& file,
                                   const std::string& place);

}  // namespace glint
