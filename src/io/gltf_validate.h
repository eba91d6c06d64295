#pragma once

#include <tiny_gltf.h>

#include <string>

namespace glint {

// tinygltf accepts most of glTF-Validator's invalid files, so glint checks the structure it
// relies on before reading any data: every buffer, buffer view and accessor (references, types,
// alignment and bounds, overflow-safe), references from meshes, materials, textures, nodes and
// scenes, and the node graph (no cycles, one parent per node). Throws InputError naming the
// glTF path ("accessors[3].count").
void validate_gltf_document(const tinygltf::Model& model, const std::string& source);

}  // namespace glint
