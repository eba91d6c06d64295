#pragma once

#include <string>

#include "io/json_value.h"
#include "scene/fog_settings.h"

namespace glint {

// The "fog" member of a JSON scene (documented in docs/scene-format.md).
FogSettings read_fog(const JsonValue& value);

}  // namespace glint
