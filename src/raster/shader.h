#pragma once

#include <concepts>

#include "core/math.h"

namespace glint {

// What flows from the vertex stage to the pixel stage: up to kMaxVaryings floats, interpolated
// perspective-correctly across each triangle (an HLSL/GLSL shader's varyings / TEXCOORDn).
inline constexpr int kMaxVaryings = 16;
struct Varyings {
    float v[kMaxVaryings];
};

struct VertexInput {
    Vec3 position;  // object space
    Vec3 normal;    // object space, unit (the face normal where the mesh has none)
    Vec2 uv;
};

struct ClipVertex {
    Vec4 position;  // clip space (OpenGL convention: visible when −w ≤ x, y, z ≤ w)
    Varyings varyings;
};

// A pixel function that also takes the varyings' screen-space derivatives (the change to the
// next pixel in x and in y), as texture filtering needs; the rasterizer then computes them.
template <typename S>
concept ShaderWithDerivatives = requires(const S& shader, const Varyings& v) {
    { shader.pixel(v, v, v) } -> std::same_as<Color>;
};

// A programmable shader, the role an HLSL/GLSL effect plays: any type with a vertex function
// (object-space vertex → clip position and varyings) and a pixel function (interpolated varyings
// → linear colour, optionally with their derivatives), and the number of varyings it uses.
// Uniforms (matrices, material, lights) are the shader object's own members. The pipeline is a
// template over the shader type, so a shader's functions are called directly, without virtual
// dispatch.
template <typename S>
concept Shader = requires(const S& shader, const VertexInput& in, const Varyings& varyings) {
    { S::kVaryings } -> std::convertible_to<int>;
    { shader.vertex(in) } -> std::same_as<ClipVertex>;
}
&&(ShaderWithDerivatives<S> || requires(const S& shader, const Varyings& varyings) {
    { shader.pixel(varyings) } -> std::same_as<Color>;
});

}  // namespace glint
