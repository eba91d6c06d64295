#include "io/gltf_material.h"

#include <cmath>

#include "core/error.h"
#include "io/gltf_texture_transform.h"
#include "io/gltf_values.h"
#include "io/image_io.h"

namespace glint {

namespace {

TextureWrap wrap_of(int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return TextureWrap::kClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return TextureWrap::kMirroredRepeat;
        default:
            return TextureWrap::kRepeat;
    }
}

// glTF's sampler: wrap per axis; NEAREST magnification; minification by mipmaps only for the
// *_MIPMAP_* filters (and by default, where the file leaves it to the renderer).
TextureSampler sampler_of(const tinygltf::Sampler& s) {
    TextureSampler out;
    out.wrap_u = wrap_of(s.wrapS);
    out.wrap_v = wrap_of(s.wrapT);
    out.nearest = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
    out.mipmaps = s.minFilter != TINYGLTF_TEXTURE_FILTER_NEAREST &&
                  s.minFilter != TINYGLTF_TEXTURE_FILTER_LINEAR;
    return out;
}

}  // namespace

int gltf_texcoord_of(const tinygltf::TextureInfo& info) {
    auto ext = info.extensions.find("KHR_texture_transform");
    if (ext != info.extensions.end() && ext->second.Has("texCoord"))
        return int(gltf_number_or(ext->second, "texCoord", info.texCoord));
    return info.texCoord;
}

GltfMaterialConverter::GltfMaterialConverter(const tinygltf::Model& model,
                                             const std::string& source, Scene& scene,
                                             Warn warn_once)
    : m_(model), source_(source), scene_(scene), warn_once_(std::move(warn_once)) {}

int32_t GltfMaterialConverter::convert(size_t index) {
    const tinygltf::Material& g = m_.materials[index];
    const auto& pbr = g.pbrMetallicRoughness;
    const std::string place = "materials[" + std::to_string(index) + "]";
    Material m;
    m.name = g.name;
    m.set_base_color(Color(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]));
    m.alpha = float(pbr.baseColorFactor[3]);
    m.metallic_roughness = true;
    m.metallic = float(pbr.metallicFactor);
    m.roughness = float(pbr.roughnessFactor);
    m.one_sided = !g.doubleSided;
    if (g.emissiveFactor.size() == 3)
        m.emission = Color(g.emissiveFactor[0], g.emissiveFactor[1], g.emissiveFactor[2]);

    if (g.alphaMode == "MASK") m.alpha_mode = AlphaMode::kMask;
    if (g.alphaMode == "BLEND") m.alpha_mode = AlphaMode::kBlend;
    if (!(g.alphaCutoff >= 0.0 && std::isfinite(g.alphaCutoff)))
        throw InputError(source_, place + ".alphaCutoff", "must be a number ≥ 0");
    m.alpha_cutoff = float(g.alphaCutoff);

    auto ext = [&](const char* name) -> const tinygltf::Value* {
        auto it = g.extensions.find(name);
        return it == g.extensions.end() ? nullptr : &it->second;
    };
    if (ext("KHR_materials_unlit")) m.unlit = true;
    if (const auto* e = ext("KHR_materials_emissive_strength")) {
        double strength = gltf_number_or(*e, "emissiveStrength", 1.0);
        if (!(strength >= 0.0 && std::isfinite(strength)))
            throw InputError(source_, place + ".extensions.KHR_materials_emissive_strength",
                             "emissiveStrength must be a non-negative number");
        m.emission *= float(strength);
    }
    if (const auto* e = ext("KHR_materials_ior")) {
        double ior = gltf_number_or(*e, "ior", 1.5);
        m.ior = ior >= 1.0 && std::isfinite(ior) ? float(ior) : 1.5f;
    }

    auto transform_of = [](const tinygltf::ExtensionMap& extensions) -> const tinygltf::Value* {
        auto t = extensions.find("KHR_texture_transform");
        return t == extensions.end() ? nullptr : &t->second;
    };
    auto read = [&](const tinygltf::TextureInfo& info, const char* name, bool srgb) {
        if (info.index < 0) return TextureRef{};
        return texture_of(info.index, gltf_texcoord_of(info), transform_of(info.extensions),
                          place + "." + name, srgb);
    };
    m.base_color_map = read(pbr.baseColorTexture, "baseColorTexture", true);
    m.metallic_roughness_map =
        read(pbr.metallicRoughnessTexture, "metallicRoughnessTexture", false);
    m.emission_map = read(g.emissiveTexture, "emissiveTexture", true);
    if (g.normalTexture.index >= 0) {
        m.normal_map =
            texture_of(g.normalTexture.index, g.normalTexture.texCoord,
                       transform_of(g.normalTexture.extensions), place + ".normalTexture", false);
        m.normal_scale = float(g.normalTexture.scale);
    }
    if (g.occlusionTexture.index >= 0) {
        m.occlusion_map = texture_of(g.occlusionTexture.index, g.occlusionTexture.texCoord,
                                     transform_of(g.occlusionTexture.extensions),
                                     place + ".occlusionTexture", false);
        m.occlusion_strength = float(glm::clamp(g.occlusionTexture.strength, 0.0, 1.0));
    }
    read_layers(g, place, m);
    return scene_.add_material(m);
}

TextureRef GltfMaterialConverter::texture_of(int index, int texcoord,
                                             const tinygltf::Value* transform,
                                             const std::string& place, bool srgb) {
    TextureRef ref;
    if (transform) ref.uv_transform = gltf_texture_transform(*transform);
    if (texcoord < 0 || texcoord > 1) {
        warn_once_(place + " reads TEXCOORD_" + std::to_string(texcoord) +
                   ": only sets 0 and 1 are supported; the texture is ignored");
        return ref;
    }
    ref.uv_set = texcoord;
    const tinygltf::Texture& texture = m_.textures[size_t(index)];
    if (texture.source < 0) {
        warn_once_(place + ": texture has no image; using the factors alone");
        return ref;
    }
    ref.texture = decode_image(texture.source, texture.sampler, srgb);
    return ref;
}

int32_t GltfMaterialConverter::decode_image(int image, int sampler, bool srgb) {
    auto cached = textures_.find({image, sampler, srgb});
    if (cached != textures_.end()) return cached->second;
    const tinygltf::Image& img = m_.images[size_t(image)];
    const std::string place = "images[" + std::to_string(image) + "]";
    const uint8_t* data = img.image.data();
    size_t size = img.image.size();
    if (img.bufferView >= 0) {
        const auto& view = m_.bufferViews[size_t(img.bufferView)];
        data = m_.buffers[size_t(view.buffer)].data.data() + view.byteOffset;
        size = view.byteLength;
    }
    int32_t result = -1;
    if (size == 0) {
        warn_once_(place + ": image '" + img.uri + "' could not be read; using the factors alone");
    } else {
        // The same image under another sampler is copied, not decoded again.
        Texture decoded;
        int32_t earlier = -1;
        for (const auto& [key, texture] : textures_)
            if (std::get<0>(key) == image && std::get<2>(key) == srgb) earlier = texture;
        if (earlier >= 0) {
            decoded = scene_.textures[size_t(earlier)];
        } else {
            try {
                decoded = decode_texture(data, size, source_ + ":" + place, srgb);
            } catch (const InputError& e) {
                throw InputError(source_, place, std::string("cannot decode image: ") + e.what());
            }
        }
        if (sampler >= 0) decoded.sampler = sampler_of(m_.samplers[size_t(sampler)]);
        scene_.textures.push_back(std::move(decoded));
        result = int32_t(scene_.textures.size() - 1);
    }
    textures_[{image, sampler, srgb}] = result;
    return result;
}

}  // namespace glint
