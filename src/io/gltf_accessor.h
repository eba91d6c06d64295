#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace glint {

// Reads glTF accessors into flat arrays, converting any component type (normalised or not) to
// float and applying sparse substitution. Call only on accessors that validate_gltf_document
// has checked; element reads assume their bounds hold.
class GltfAccessorReader {
  public:
    explicit GltfAccessorReader(const tinygltf::Model& model) : model_(model) {}

    // count × components floats; throws InputError for a bad sparse block or a non-finite value
    // (`place` is the accessor's glTF path, used in the message).
    std::vector<float> read_floats(int accessor, const std::string& source,
                                   const std::string& place) const;
    std::vector<uint32_t> read_indices(int accessor) const;

  private:
    // An accessor without a bufferView is zeros (sparse values on top): as many as any accessor
    // with data holds (at least 65,536), and what fits in memory, or a 385-byte file could ask
    // for gigabytes.
    void check_zeros_are_justified(const tinygltf::Accessor& a, const std::string& source,
                                   const std::string& place) const;
    const tinygltf::Model& model_;
};

int gltf_component_count(int type);           // 1 for SCALAR ... 16 for MAT4; 0 for an unknown type
int gltf_component_size(int component_type);  // bytes; 0 for an unknown component type

}  // namespace glint
