#include "io/gltf_unsupported.h"

#include <set>

namespace glint {

namespace {

// glint samples every texture bilinearly with repeat wrapping (and trilinearly in the
// rasterizer): a sampler asking for anything else is not followed.
bool sampler_followed(const tinygltf::Sampler& s) {
    const bool repeat =
        s.wrapS == TINYGLTF_TEXTURE_WRAP_REPEAT && s.wrapT == TINYGLTF_TEXTURE_WRAP_REPEAT;
    const bool linear_mag = s.magFilter == -1 || s.magFilter == TINYGLTF_TEXTURE_FILTER_LINEAR;
    return repeat && linear_mag;
}

class FeatureList {
  public:
    void add(const std::string& feature, const std::string& where, const std::string& effect) {
        if (seen_.insert(feature).second)
            lines_.push_back(feature + " (" + where + ") is not supported; " + effect);
    }
    std::vector<std::string> lines() && { return std::move(lines_); }

  private:
    std::set<std::string> seen_;
    std::vector<std::string> lines_;
};

}  // namespace

std::vector<std::string> unsupported_gltf_features(const tinygltf::Model& model) {
    FeatureList out;
    for (size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& m = model.materials[i];
        const std::string at = "materials[" + std::to_string(i) + "]";
        const auto& pbr = m.pbrMetallicRoughness;
        if (m.normalTexture.index >= 0)
            out.add("normalTexture", at, "the interpolated normals are used");
        if (m.occlusionTexture.index >= 0)
            out.add("occlusionTexture", at, "nothing is darkened by it");
        if (m.emissiveTexture.index >= 0)
            out.add("emissiveTexture", at, "emissiveFactor applies everywhere");
        if (m.alphaMode == "MASK" || m.alphaMode == "BLEND")
            out.add("alphaMode " + m.alphaMode, at, "the surface is drawn opaque");
    }
    for (size_t i = 0; i < model.samplers.size(); ++i)
        if (!sampler_followed(model.samplers[i]))
            out.add("sampler wrap or filter mode", "samplers[" + std::to_string(i) + "]",
                    "textures repeat and are filtered linearly");
    for (size_t i = 0; i < model.meshes.size(); ++i)
        for (size_t p = 0; p < model.meshes[i].primitives.size(); ++p)
            if (model.meshes[i].primitives[p].attributes.count("COLOR_0"))
                out.add("COLOR_0",
                        "meshes[" + std::to_string(i) + "].primitives[" + std::to_string(p) + "]",
                        "vertex colours are ignored");
    return std::move(out).lines();
}

}  // namespace glint
