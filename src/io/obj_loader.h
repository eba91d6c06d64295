#pragma once

#include <string>

#include "core/diagnostics.h"
#include "io/import_options.h"
#include "scene/scene.h"

namespace glint {

// Wavefront OBJ with its MTL materials, read by tinyobjloader and validated here: every index,
// every number. One mesh (and instance) per OBJ object or group. The MTL mapping onto glint's
// materials is documented in docs/scene-format.md.
void load_obj(const std::string& path, const ImportOptions& options, Scene& scene,
              Diagnostics& diagnostics);

// The same from text in memory; MTL files (and textures) are looked up in `base_dir`.
void load_obj_from_string(const std::string& text, const std::string& source_name,
                          const std::string& base_dir, const ImportOptions& options, Scene& scene,
                          Diagnostics& diagnostics);

}  // namespace glint
