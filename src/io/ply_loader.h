#pragma once

#include <string>

#include "core/diagnostics.h"
#include "io/import_options.h"
#include "scene/mesh.h"
#include "scene/scene.h"

namespace glint {

// Reads a PLY mesh (ASCII, binary little- or big-endian): vertex x, y, z and, where present,
// normals (nx, ny, nz), texture coordinates (u, v / s, t / texture_u, texture_v) and colours
// (red, green, blue[, alpha]: 8-bit or float), and faces as vertex_indices (or vertex_index)
// lists, polygons fanned into triangles. Every count, index and number is checked; a bad file
// is an InputError naming it and the place (the header line, or the element and its number).
// Other elements and properties are skipped, each warned about once.
TriangleMesh read_ply(const std::string& path, Diagnostics& diagnostics);
TriangleMesh read_ply_from_memory(const std::string& bytes, const std::string& source,
                                  Diagnostics& diagnostics);

// One instance of the PLY mesh at `path`, placed by options.world_from_file, with
// options.material_override (or the default material).
void load_ply(const std::string& path, const ImportOptions& options, Scene& scene,
              Diagnostics& diagnostics);

}  // namespace glint
