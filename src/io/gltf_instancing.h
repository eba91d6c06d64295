#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "io/gltf_accessor.h"

namespace glint {

// EXT_mesh_gpu_instancing: the local transform T·R·S of each instance of a node's mesh, from its
// TRANSLATION, ROTATION and SCALE accessors (each optional; all of one count). Throws
// InputError naming the node's extension for a missing or ill-typed accessor, counts that differ
// or more than 10⁶ instances.
std::vector<glm::dmat4> gltf_instance_transforms(const tinygltf::Model& model,
                                                 const GltfAccessorReader& accessors,
                                                 const tinygltf::Value& extension,
                                                 const std::string& source,
                                                 const std::string& place);

}  // namespace glint
