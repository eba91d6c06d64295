#pragma once

#include <tiny_gltf.h>

namespace glint {

// A number member of a glTF JSON object (an extension's), or `fallback` where the object lacks
// it or it is not a number.
inline double gltf_number_or(const tinygltf::Value& object, const char* key, double fallback) {
    if (!object.IsObject() || !object.Has(key)) return fallback;
    const tinygltf::Value& v = object.Get(key);
    return v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : fallback;
}

}  // namespace glint
