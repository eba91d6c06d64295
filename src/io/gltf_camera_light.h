#pragma once

#include <tiny_gltf.h>

#include <string>

#include "scene/camera.h"
#include "scene/light.h"

namespace glint {

// Checks a glTF camera's projection (every camera in the file, used or not). Throws InputError
// naming `place` ("cameras[2]").
void validate_gltf_camera(const tinygltf::Camera& camera, const std::string& source,
                          const std::string& place);

// A perspective or orthographic camera (validate_gltf_camera's) placed by its node's world
// matrix. The node may scale; the view keeps only its position and orientation.
Camera gltf_camera(const tinygltf::Camera& camera, const glm::dmat4& world_from_node);

// A KHR_lights_punctual light before a node places it (position and direction are the node's).
// Throws InputError naming `place` for a bad type, colour, intensity, range or cone.
Light convert_gltf_light(const tinygltf::Light& light, const std::string& source,
                         const std::string& place);

}  // namespace glint
