#include <cmath>

#include "core/error.h"
#include "io/gltf_material.h"
#include "io/gltf_values.h"

namespace glint {

namespace {

const tinygltf::Value* extension_of(const tinygltf::Material& g, const char* name) {
    auto it = g.extensions.find(name);
    return it == g.extensions.end() ? nullptr : &it->second;
}

}  // namespace

TextureRef GltfMaterialConverter::extension_texture(const tinygltf::Value& extension,
                                                    const char* key, const std::string& place,
                                                    bool srgb, float* scale) {
    if (!extension.IsObject() || !extension.Has(key)) return {};
    const tinygltf::Value& info = extension.Get(key);
    const std::string where = place + "." + key;
    const double index = gltf_number_or(info, "index", -1.0);
    if (!(index >= 0.0 && index < double(m_.textures.size()) && index == std::floor(index)))
        throw InputError(source_, where + ".index", "is not the index of a texture in the file");
    const tinygltf::Value* transform = nullptr;
    if (info.Has("extensions") && info.Get("extensions").Has("KHR_texture_transform"))
        transform = &info.Get("extensions").Get("KHR_texture_transform");
    double texcoord = gltf_number_or(info, "texCoord", 0.0);
    if (transform) texcoord = gltf_number_or(*transform, "texCoord", texcoord);
    if (!(texcoord >= 0.0 && texcoord <= 1e6 && texcoord == std::floor(texcoord)))
        throw InputError(source_, where + ".texCoord", "must be a non-negative integer");
    if (scale) *scale = float(gltf_number_or(info, "scale", 1.0));
    return texture_of(int(index), int(texcoord), transform, where, srgb);
}

// Factors outside their ranges are clamped into them, as viewers do; what cannot be a number
// (NaN, infinities) is an error naming the place.
void GltfMaterialConverter::read_layers(const tinygltf::Material& g, const std::string& place,
                                        Material& m) {
    auto factor = [&](const tinygltf::Value& e, const std::string& where, const char* key,
                      double fallback, double lo, double hi) {
        const double v = gltf_number_or(e, key, fallback);
        if (!std::isfinite(v))
            throw InputError(source_, where + "." + key, "must be a finite number");
        return float(std::clamp(v, lo, hi));
    };
    auto color = [&](const tinygltf::Value& e, const std::string& where, const char* key,
                     Color fallback) {
        if (!e.Has(key)) return fallback;
        const tinygltf::Value& v = e.Get(key);
        if (!v.IsArray() || v.ArrayLen() != 3)
            throw InputError(source_, where + "." + key, "must be an array of three numbers");
        Color c;
        for (int i = 0; i < 3; ++i) {
            const tinygltf::Value& x = v.Get(i);
            const double d = x.IsNumber() || x.IsInt() ? x.GetNumberAsDouble() : NAN;
            if (!std::isfinite(d) || d < 0.0)
                throw InputError(source_, where + "." + key,
                                 "must hold three non-negative numbers");
            c[i] = float(d);
        }
        return c;
    };
    const std::string ext = place + ".extensions.";

    if (const auto* e = extension_of(g, "KHR_materials_transmission")) {
        const std::string where = ext + "KHR_materials_transmission";
        m.transmission = factor(*e, where, "transmissionFactor", 0.0, 0.0, 1.0);
        m.transmission_map = extension_texture(*e, "transmissionTexture", where, false);
    }
    if (const auto* e = extension_of(g, "KHR_materials_clearcoat")) {
        const std::string where = ext + "KHR_materials_clearcoat";
        ClearcoatLayer& c = m.clearcoat;
        c.factor = factor(*e, where, "clearcoatFactor", 0.0, 0.0, 1.0);
        c.factor_map = extension_texture(*e, "clearcoatTexture", where, false);
        c.roughness = factor(*e, where, "clearcoatRoughnessFactor", 0.0, 0.0, 1.0);
        c.roughness_map = extension_texture(*e, "clearcoatRoughnessTexture", where, false);
        c.normal_map =
            extension_texture(*e, "clearcoatNormalTexture", where, false, &c.normal_scale);
    }
    if (const auto* e = extension_of(g, "KHR_materials_sheen")) {
        const std::string where = ext + "KHR_materials_sheen";
        SheenLayer& s = m.sheen;
        s.color = glm::min(color(*e, where, "sheenColorFactor", Color(0.0f)), Color(1.0f));
        s.color_map = extension_texture(*e, "sheenColorTexture", where, true);
        s.roughness = factor(*e, where, "sheenRoughnessFactor", 0.0, 0.0, 1.0);
        s.roughness_map = extension_texture(*e, "sheenRoughnessTexture", where, false);
    }
    if (const auto* e = extension_of(g, "KHR_materials_specular")) {
        const std::string where = ext + "KHR_materials_specular";
        SpecularLayer& s = m.specular_layer;
        s.factor = factor(*e, where, "specularFactor", 1.0, 0.0, 1.0);
        s.factor_map = extension_texture(*e, "specularTexture", where, false);
        // Colours above 1 brighten F0 in the specification; glint's coat tints its Fresnel
        // curve, which must stay a reflectance.
        s.color = glm::min(color(*e, where, "specularColorFactor", Color(1.0f)), Color(1.0f));
        s.color_map = extension_texture(*e, "specularColorTexture", where, true);
    }
    if (const auto* e = extension_of(g, "KHR_materials_volume")) {
        const std::string where = ext + "KHR_materials_volume";
        VolumeLayer& v = m.volume;
        v.thickness = factor(*e, where, "thicknessFactor", 0.0, 0.0, 1e30);
        const double distance = gltf_number_or(*e, "attenuationDistance", INFINITY);
        if (!(distance > 0.0))
            throw InputError(source_, where + ".attenuationDistance", "must be positive");
        v.attenuation_distance = float(distance);
        v.attenuation_color =
            glm::min(color(*e, where, "attenuationColor", Color(1.0f)), Color(1.0f));
        // The ray tracers measure the distance inside; thicknessTexture only serves
        // rasterizers that approximate it, which glint's does not do for refraction.
    }
}

}  // namespace glint
