#pragma once

#include <tiny_gltf.h>

#include <functional>
#include <map>
#include <string>
#include <tuple>

#include "scene/scene.h"

namespace glint {

// The texture-coordinate set a glTF texture reads: texCoord, or its KHR_texture_transform's.
int gltf_texcoord_of(const tinygltf::TextureInfo& info);

// Converts glTF materials into scene materials, decoding each image the first time a material
// uses it (once per colour space and sampler) and appending it to scene.textures.
class GltfMaterialConverter {
  public:
    using Warn = std::function<void(const std::string&)>;
    GltfMaterialConverter(const tinygltf::Model& model, const std::string& source, Scene& scene,
                          Warn warn_once);

    // The scene material of materials[index].
    int32_t convert(size_t index);

  private:
    // The material extensions that layer over metallic-roughness (gltf_material_layers.cpp):
    // KHR_materials_clearcoat, sheen, specular, volume and transmission's texture.
    void read_layers(const tinygltf::Material& g, const std::string& place, Material& m);
    // A textureInfo inside an extension's JSON (`key` of `extension`): none where absent;
    // `scale` receives a normal texture's scale.
    TextureRef extension_texture(const tinygltf::Value& extension, const char* key,
                                 const std::string& place, bool srgb, float* scale = nullptr);
    // A material's texture as a TextureRef (texture −1 where it has no usable image), with its
    // KHR_texture_transform object (or none).
    TextureRef texture_of(int index, int texcoord, const tinygltf::Value* transform,
                          const std::string& place, bool srgb);
    int32_t decode_image(int image, int sampler, bool srgb);

    const tinygltf::Model& m_;
    const std::string& source_;
    Scene& scene_;
    Warn warn_once_;
    std::map<std::tuple<int, int, bool>, int32_t> textures_;  // by image, sampler, colour space
};

}  // namespace glint
