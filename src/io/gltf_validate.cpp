#include "io/gltf_validate.h"

#include <cmath>
#include <cstring>
#include <vector>

#include "core/error.h"
#include "io/gltf_accessor.h"

namespace glint {

namespace {

class Validator {
  public:
    Validator(const tinygltf::Model& model, const std::string& source)
        : m_(model), source_(source) {}

    void run() {
        for (size_t i = 0; i < m_.buffers.size(); ++i) buffer(i);
        for (size_t i = 0; i < m_.bufferViews.size(); ++i) buffer_view(i);
        for (size_t i = 0; i < m_.accessors.size(); ++i) accessor(i);
        for (size_t i = 0; i < m_.images.size(); ++i) image(i);
        for (size_t i = 0; i < m_.textures.size(); ++i) texture(i);
        for (size_t i = 0; i < m_.materials.size(); ++i) material(i);
        for (size_t i = 0; i < m_.meshes.size(); ++i) mesh(i);
        for (size_t i = 0; i < m_.nodes.size(); ++i) node(i);
        node_graph();
        for (size_t i = 0; i < m_.scenes.size(); ++i)
            for (size_t k = 0; k < m_.scenes[i].nodes.size(); ++k)
                ref(m_.scenes[i].nodes[k], m_.nodes.size(),
                    path("scenes", i) + ".nodes[" + std::to_string(k) + "]");
        if (m_.defaultScene >= 0) ref(m_.defaultScene, m_.scenes.size(), "scene");
    }

  private:
    [[noreturn]] void fail(const std::string& place, const std::string& what) const {
        throw InputError(source_, place, what);
    }
    static std::string path(const char* array, size_t i) {
        return std::string(array) + "[" + std::to_string(i) + "]";
    }

    void ref(int index, size_t count, const std::string& place) const {
        if (index < 0 || size_t(index) >= count)
            fail(place, "refers to index " + std::to_string(index) + ", which does not exist (" +
                            std::to_string(count) + " defined)");
    }

    void buffer(size_t i) const {
        if (m_.buffers[i].data.empty()) fail(path("buffers", i), "buffer has no data");
    }

    void buffer_view(size_t i) const {
        const auto& v = m_.bufferViews[i];
        std::string p = path("bufferViews", i);
        ref(v.buffer, m_.buffers.size(), p + ".buffer");
        if (v.byteLength == 0) fail(p + ".byteLength", "must be at least 1");
        size_t size = m_.buffers[size_t(v.buffer)].data.size();
        if (v.byteOffset > size || v.byteLength > size - v.byteOffset)
            fail(p, "bytes [" + std::to_string(v.byteOffset) + ", " +
                        std::to_string(uint64_t(v.byteOffset) + v.byteLength) +
                        ") lie outside buffer " + std::to_string(v.buffer) + " of " +
                        std::to_string(size) + " bytes");
        if (v.byteStride != 0 && (v.byteStride < 4 || v.byteStride > 252 || v.byteStride % 4 != 0))
            fail(p + ".byteStride", "must be a multiple of 4 between 4 and 252");
        if (v.byteStride > v.byteLength) fail(p + ".byteStride", "is larger than the buffer view");
        if (v.byteStride != 0 && v.target == TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER)
            fail(p + ".byteStride", "index buffer views must not have a byteStride");
    }

    void accessor(size_t i) const {
        const auto& a = m_.accessors[i];
        std::string p = path("accessors", i);
        int component_size = gltf_component_size(a.componentType);
        int components = gltf_component_count(a.type);
        if (component_size == 0)
            fail(p + ".componentType", "invalid component type " + std::to_string(a.componentType));
        if (components == 0) fail(p + ".type", "invalid accessor type");
        if (a.count < 1) fail(p + ".count", "must be at least 1");
        if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                             a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
            fail(p + ".normalized", "only byte and short components can be normalized");
        const uint64_t element = uint64_t(component_size) * uint64_t(components);
        if (a.bufferView < 0) {
            if (a.byteOffset != 0) fail(p + ".byteOffset", "needs a bufferView");
        } else {
            ref(a.bufferView, m_.bufferViews.size(), p + ".bufferView");
            const auto& v = m_.bufferViews[size_t(a.bufferView)];
            uint64_t stride = v.byteStride ? v.byteStride : element;
            if (stride < element)
                fail(p, "buffer view stride " + std::to_string(stride) +
                            " is smaller than an element");
            if (a.byteOffset % size_t(component_size) != 0)
                fail(p + ".byteOffset", "is not a multiple of the component size");
            if ((v.byteOffset + a.byteOffset) % size_t(component_size) != 0)
                fail(p,
                     "buffer view offset plus accessor offset is not a multiple of the component "
                     "size");
            // count ≤ byteLength keeps the product below 2^64 for any real buffer.
            if (a.count > v.byteLength ||
                uint64_t(a.byteOffset) + stride * (a.count - 1) + element > v.byteLength)
                fail(p, std::to_string(a.count) + " elements do not fit in bufferViews[" +
                            std::to_string(a.bufferView) + "] of " + std::to_string(v.byteLength) +
                            " bytes");
        }
        if (a.sparse.isSparse) sparse(a, p, element);
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && a.bufferView >= 0)
            finite_floats(a, p, element);
    }

    void finite_floats(const tinygltf::Accessor& a, const std::string& p, uint64_t element) const {
        const auto& v = m_.bufferViews[size_t(a.bufferView)];
        size_t stride = v.byteStride ? v.byteStride : size_t(element);
        const uint8_t* base =
            m_.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
        for (size_t i = 0; i < a.count; ++i)
            for (size_t c = 0; c < element / 4; ++c) {
                float f;
                std::memcpy(&f, base + i * stride + c * 4, 4);
                if (!std::isfinite(f))
                    fail(p, "element " + std::to_string(i) + " is not a finite number");
            }
    }

    void sparse(const tinygltf::Accessor& a, const std::string& p, uint64_t element) const {
        const auto& s = a.sparse;
        if (s.count < 1 || size_t(s.count) > a.count)
            fail(p + ".sparse.count", "must be between 1 and the accessor's count");
        int index_size = gltf_component_size(s.indices.componentType);
        if (s.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
            s.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
            s.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || index_size == 0)
            fail(p + ".sparse.indices.componentType", "must be an unsigned integer type");
        sparse_block(s.indices.bufferView, s.indices.byteOffset,
                     uint64_t(index_size) * uint64_t(s.count), p + ".sparse.indices");
        sparse_block(s.values.bufferView, s.values.byteOffset, element * uint64_t(s.count),
                     p + ".sparse.values");
    }

    void sparse_block(int view, int offset, uint64_t bytes, const std::string& p) const {
        ref(view, m_.bufferViews.size(), p + ".bufferView");
        const auto& v = m_.bufferViews[size_t(view)];
        if (offset < 0 || uint64_t(offset) + bytes > v.byteLength)
            fail(p, "runs past the end of its buffer view");
        if (v.byteStride != 0) fail(p, "sparse data must not use a byteStride");
    }

    void image(size_t i) const {
        const auto& img = m_.images[i];
        if (img.bufferView >= 0) {
            ref(img.bufferView, m_.bufferViews.size(), path("images", i) + ".bufferView");
            if (m_.bufferViews[size_t(img.bufferView)].byteStride != 0)
                fail(path("images", i) + ".bufferView",
                     "an image's buffer view must not have a byteStride");
        }
    }

    void texture(size_t i) const {
        const auto& t = m_.textures[i];
        if (t.source >= 0) ref(t.source, m_.images.size(), path("textures", i) + ".source");
        if (t.sampler >= 0) ref(t.sampler, m_.samplers.size(), path("textures", i) + ".sampler");
    }

    void material(size_t i) const {
        const auto& mat = m_.materials[i];
        std::string p = path("materials", i);
        auto texture_ref = [&](int index, const char* name) {
            if (index >= 0) ref(index, m_.textures.size(), p + "." + name + ".index");
        };
        texture_ref(mat.pbrMetallicRoughness.baseColorTexture.index,
                    "pbrMetallicRoughness.baseColorTexture");
        texture_ref(mat.pbrMetallicRoughness.metallicRoughnessTexture.index,
                    "pbrMetallicRoughness.metallicRoughnessTexture");
        texture_ref(mat.normalTexture.index, "normalTexture");
        texture_ref(mat.occlusionTexture.index, "occlusionTexture");
        texture_ref(mat.emissiveTexture.index, "emissiveTexture");
        const auto& factor = mat.pbrMetallicRoughness.baseColorFactor;
        if (factor.size() != 4)
            fail(p + ".pbrMetallicRoughness.baseColorFactor", "must have 4 components");
        for (double f : factor)
            if (!(f >= 0.0 && f <= 1.0))
                fail(p + ".pbrMetallicRoughness.baseColorFactor", "components must lie in [0, 1]");
        for (double f : mat.emissiveFactor)
            if (!(f >= 0.0 && f <= 1.0))
                fail(p + ".emissiveFactor", "components must lie in [0, 1]");
        double metal = mat.pbrMetallicRoughness.metallicFactor,
               rough = mat.pbrMetallicRoughness.roughnessFactor;
        if (!(metal >= 0.0 && metal <= 1.0))
            fail(p + ".pbrMetallicRoughness.metallicFactor", "must lie in [0, 1]");
        if (!(rough >= 0.0 && rough <= 1.0))
            fail(p + ".pbrMetallicRoughness.roughnessFactor", "must lie in [0, 1]");
    }

    void mesh(size_t i) const {
        const auto& mesh = m_.meshes[i];
        if (mesh.primitives.empty())
            fail(path("meshes", i) + ".primitives", "a mesh needs at least one primitive");
        for (size_t k = 0; k < mesh.primitives.size(); ++k) {
            const auto& prim = mesh.primitives[k];
            std::string p = path("meshes", i) + ".primitives[" + std::to_string(k) + "]";
            for (const auto& [name, accessor] : prim.attributes)
                ref(accessor, m_.accessors.size(), p + ".attributes." + name);
            if (prim.indices >= 0) ref(prim.indices, m_.accessors.size(), p + ".indices");
            if (prim.material >= 0) ref(prim.material, m_.materials.size(), p + ".material");
            if (prim.mode < 0 || prim.mode > 6)
                fail(p + ".mode", "invalid primitive mode " + std::to_string(prim.mode));
            for (size_t t = 0; t < prim.targets.size(); ++t)
                for (const auto& [name, accessor] : prim.targets[t])
                    ref(accessor, m_.accessors.size(),
                        p + ".targets[" + std::to_string(t) + "]." + name);
        }
    }

    void node(size_t i) const {
        const auto& n = m_.nodes[i];
        std::string p = path("nodes", i);
        if (n.mesh >= 0) ref(n.mesh, m_.meshes.size(), p + ".mesh");
        if (n.camera >= 0) ref(n.camera, m_.cameras.size(), p + ".camera");
        if (n.skin >= 0) ref(n.skin, m_.skins.size(), p + ".skin");
        for (size_t c = 0; c < n.children.size(); ++c)
            ref(n.children[c], m_.nodes.size(), p + ".children[" + std::to_string(c) + "]");
        auto finite = [&](const std::vector<double>& values, size_t expected, const char* name) {
            if (!values.empty() && values.size() != expected)
                fail(p + "." + name, "must have " + std::to_string(expected) + " numbers");
            for (double v : values)
                if (!std::isfinite(v)) fail(p + "." + name, "must be finite");
        };
        finite(n.matrix, 16, "matrix");
        finite(n.translation, 3, "translation");
        finite(n.rotation, 4, "rotation");
        finite(n.scale, 3, "scale");
    }

    // Every node has at most one parent and no node is its own ancestor; otherwise walking the
    // hierarchy would not end (or would draw a node twice).
    void node_graph() const {
        std::vector<int> parent(m_.nodes.size(), -1);
        for (size_t i = 0; i < m_.nodes.size(); ++i)
            for (int child : m_.nodes[i].children) {
                if (parent[size_t(child)] >= 0 || child == int(i))
                    fail(path("nodes", size_t(child)),
                         "node has more than one parent or is its own child");
                parent[size_t(child)] = int(i);
            }
        for (size_t i = 0; i < m_.nodes.size(); ++i) {
            size_t steps = 0;
            for (int p = parent[i]; p >= 0; p = parent[size_t(p)])
                if (++steps > m_.nodes.size()) fail(path("nodes", i), "node hierarchy has a loop");
        }
        for (size_t s = 0; s < m_.scenes.size(); ++s)
            for (int root : m_.scenes[s].nodes)
                if (root >= 0 && size_t(root) < parent.size() && parent[size_t(root)] >= 0)
                    fail(path("scenes", s),
                         "scene lists node " + std::to_string(root) + ", which is not a root");
    }

    const tinygltf::Model& m_;
    const std::string& source_;
};

}  // namespace

void validate_gltf_document(const tinygltf::Model& model, const std::string& source) {
    Validator(model, source).run();
}

}  // namespace glint
