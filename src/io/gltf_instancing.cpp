#include "io/gltf_instancing.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/error.h"

namespace glint {

namespace {

constexpr size_t kMaxInstances = 1000000;

}  // namespace

std::vector<glm::dmat4> gltf_instance_transforms(const tinygltf::Model& model,
                                                 const GltfAccessorReader& accessors,
                                                 const tinygltf::Value& extension,
                                                 const std::string& source,
                                                 const std::string& place) {
    if (!extension.IsObject() || !extension.Has("attributes") ||
        !extension.Get("attributes").IsObject())
        throw InputError(source, place, "needs an 'attributes' object");
    const tinygltf::Value& attributes = extension.Get("attributes");
    size_t count = 0;
    bool counted = false;
    // The floats of one attribute (empty when absent), checked against its expected type.
    auto read = [&](const char* name, int type) -> std::vector<float> {
        if (!attributes.Has(name)) return {};
        const std::string at = place + ".attributes." + name;
        const tinygltf::Value& v = attributes.Get(name);
        if (!v.IsInt() && !v.IsNumber()) throw InputError(source, at, "must be an accessor index");
        const int index = v.GetNumberAsInt();
        if (index < 0 || size_t(index) >= model.accessors.size())
            throw InputError(
                source, at,
                "refers to accessor " + std::to_string(index) + ", which does not exist");
        const tinygltf::Accessor& a = model.accessors[size_t(index)];
        const bool is_float = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
        const bool normalized_signed =
            a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
                             a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT);
        if (a.type != type || !(is_float || (type == TINYGLTF_TYPE_VEC4 && normalized_signed)))
            throw InputError(source, at, "has the wrong accessor type");
        if (counted && a.count != count)
            throw InputError(source, at, "has a different count than the other attributes");
        if (a.count > kMaxInstances)
            throw InputError(source, at, std::to_string(a.count) + " instances (at most 10^6)");
        count = a.count;
        counted = true;
        return accessors.read_floats(index, source, "accessors[" + std::to_string(index) + "]");
    };
    const std::vector<float> t = read("TRANSLATION", TINYGLTF_TYPE_VEC3),
                             r = read("ROTATION", TINYGLTF_TYPE_VEC4),
                             s = read("SCALE", TINYGLTF_TYPE_VEC3);
    std::vector<glm::dmat4> out;
    out.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        glm::dmat4 m(1.0);
        if (!t.empty()) m = glm::translate(m, glm::dvec3(t[3 * i], t[3 * i + 1], t[3 * i + 2]));
        if (!r.empty()) {
            glm::dquat q(r[4 * i + 3], r[4 * i], r[4 * i + 1], r[4 * i + 2]);
            const double len = glm::length(q);
            if (len > 0.0) m = m * glm::mat4_cast(q / len);
        }
        if (!s.empty()) m = glm::scale(m, glm::dvec3(s[3 * i], s[3 * i + 1], s[3 * i + 2]));
        out.push_back(m);
    }
    return out;
}

}  // namespace glint
