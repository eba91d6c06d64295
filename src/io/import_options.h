#pragma once

#include <cstdint>

#include "core/transform.h"

namespace glint {

// How a mesh file (glTF or OBJ) is placed into a scene.
struct ImportOptions {
    Transform world_from_file;       // applied on top of the file's own transforms
    int32_t material_override = -1;  // a scene material replacing the file's materials
    bool import_camera = true;       // take the file's camera when the scene has none yet
};

}  // namespace glint
