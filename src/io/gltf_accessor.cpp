#include "io/gltf_accessor.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "core/memory_budget.h"

namespace glint {

int gltf_component_count(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        case TINYGLTF_TYPE_MAT2:
            return 4;
        case TINYGLTF_TYPE_MAT3:
            return 9;
        case TINYGLTF_TYPE_MAT4:
            return 16;
        default:
            return 0;
    }
}

int gltf_component_size(int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
    }
}

namespace {

template <typename T>
T load(const uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

// glTF 2.0's normalisation: unsigned c / max, signed max(c / max, −1).
float component_as_float(const uint8_t* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return load<float>(p);
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            float v = load<int8_t>(p);
            return normalized ? std::max(v / 127.0f, -1.0f) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            float v = load<uint8_t>(p);
            return normalized ? v / 255.0f : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            float v = load<int16_t>(p);
            return normalized ? std::max(v / 32767.0f, -1.0f) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            float v = load<uint16_t>(p);
            return normalized ? v / 65535.0f : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return float(load<uint32_t>(p));
        default:
            return 0.0f;
    }
}

uint32_t component_as_index(const uint8_t* p, int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return load<uint8_t>(p);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return load<uint16_t>(p);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return load<uint32_t>(p);
        default:
            return 0;
    }
}

const uint8_t* view_data(const tinygltf::Model& model, int view, size_t offset) {
    const tinygltf::BufferView& bv = model.bufferViews[size_t(view)];
    return model.buffers[size_t(bv.buffer)].data.data() + bv.byteOffset + offset;
}

}  // namespace

void GltfAccessorReader::check_zeros_are_justified(const tinygltf::Accessor& a,
                                                   const std::string& source,
                                                   const std::string& place) const {
    size_t largest = size_t(1) << 16;
    for (const tinygltf::Accessor& other : model_.accessors)
        if (other.bufferView >= 0) largest = std::max(largest, other.count);
    if (a.count > largest)
        throw InputError(source, place,
                         "count " + std::to_string(a.count) +
                             " without a bufferView (all zeros) is more than any accessor with "
                             "data holds (" +
                             std::to_string(largest) + ")");
    check_memory_for(a.count * size_t(gltf_component_count(a.type)) * sizeof(float), source,
                     "reading " + place);
}

std::vector<float> GltfAccessorReader::read_floats(int index, const std::string& source,
                                                   const std::string& place) const {
    const tinygltf::Accessor& a = model_.accessors[size_t(index)];
    const size_t components = size_t(gltf_component_count(a.type));
    const size_t element_size = components * size_t(gltf_component_size(a.componentType));
    if (a.bufferView < 0) check_zeros_are_justified(a, source, place);
    std::vector<float> out(a.count * components, 0.0f);
    if (a.bufferView >= 0) {
        size_t stride = model_.bufferViews[size_t(a.bufferView)].byteStride;
        if (stride == 0) stride = element_size;
        const uint8_t* base = view_data(model_, a.bufferView, a.byteOffset);
        const size_t component_size = size_t(gltf_component_size(a.componentType));
        for (size_t i = 0; i < a.count; ++i)
            for (size_t c = 0; c < components; ++c)
                out[i * components + c] = component_as_float(base + i * stride + c * component_size,
                                                             a.componentType, a.normalized);
    }
    if (a.sparse.isSparse) {
        const auto& s = a.sparse;
        const uint8_t* indices =
            view_data(model_, s.indices.bufferView, size_t(s.indices.byteOffset));
        const uint8_t* values = view_data(model_, s.values.bufferView, size_t(s.values.byteOffset));
        const size_t index_size = size_t(gltf_component_size(s.indices.componentType));
        int64_t previous = -1;
        for (size_t k = 0; k < size_t(s.count); ++k) {
            uint32_t target = component_as_index(indices + k * index_size, s.indices.componentType);
            if (target >= a.count || int64_t(target) <= previous)
                throw InputError(source, place + ".sparse.indices",
                                 "sparse index " + std::to_string(target) +
                                     " is out of range or not increasing");
            previous = target;
            for (size_t c = 0; c < components; ++c)
                out[target * components + c] = component_as_float(
                    values + k * element_size + c * size_t(gltf_component_size(a.componentType)),
                    a.componentType, a.normalized);
        }
    }
    for (size_t i = 0; i < out.size(); ++i)
        if (!std::isfinite(out[i]))
            throw InputError(
                source, place,
                "element " + std::to_string(i / components) + " is not a finite number");
    return out;
}

std::vector<uint32_t> GltfAccessorReader::read_indices(int index) const {
    const tinygltf::Accessor& a = model_.accessors[size_t(index)];
    std::vector<uint32_t> out(a.count);
    size_t size = size_t(gltf_component_size(a.componentType));
    const uint8_t* base = view_data(model_, a.bufferView, a.byteOffset);
    for (size_t i = 0; i < a.count; ++i)
        out[i] = component_as_index(base + i * size, a.componentType);
    return out;
}

}  // namespace glint
