#pragma once

#include <cstdint>
#include <string>

#include "core/diagnostics.h"
#include "io/import_options.h"
#include "scene/scene.h"

namespace glint {

// glTF 2.0 (.gltf with external or embedded buffers, .glb): triangle meshes (strips and fans
// converted; points and lines skipped with a warning), the node hierarchy, metallic-roughness
// materials with base-colour textures, perspective cameras and KHR_lights_punctual;
// KHR_materials_unlit, KHR_texture_transform, KHR_mesh_quantization,
// KHR_materials_emissive_strength, KHR_materials_transmission and KHR_materials_ior are understood.
// Animations, skins and morph targets are skipped with one warning each. Everything read is
// validated first.
void load_gltf(const std::string& path, const ImportOptions& options, Scene& scene,
               Diagnostics& diagnostics);

// The same from bytes in memory; external files resolve against base_dir.
void load_gltf_from_memory(const uint8_t* data, size_t size, const std::string& source_name,
                           const std::string& base_dir, const ImportOptions& options, Scene& scene,
                           Diagnostics& diagnostics);

}  // namespace glint
