#pragma once

#include <concepts>
#include <utility>

#include "core/math.h"
#include "scene/tessellation.h"

namespace glint {

// What flows from the vertex stage to the pixel stage: up to kMaxVaryings floats, interpolated
// perspective-correctly across each triangle (an HLSL/GLSL shader's varyings / TEXCOORDn).
inline constexpr int kMaxVaryings = 24;
struct Varyings {
    float v[kMaxVaryings];
};

// The vertex stage reads the tessellated surface's vertices as they are.
using VertexInput = SurfaceVertex;

struct ClipVertex {
    Vec4 position;  // clip space (OpenGL convention: visible when −w ≤ x, y, z ≤ w)
    Varyings varyings;
};

// What the pixel function sees of one fragment: the varyings interpolated perspective-correctly
// at the pixel centre, their screen-space derivatives (the change to the next pixel in x and in
// y; zero unless the shader uses them, see below), and which side of its triangle the viewer
// sees (GLSL's gl_FrontFacing: counter-clockwise on screen is the front).
struct Fragment {
    const Varyings& varyings;
    const Varyings& ddx;
    const Varyings& ddy;
    bool front_facing;
};

// A programmable shader, the role an HLSL/GLSL effect plays: any type with a vertex function
// (object-space vertex → clip position and varyings), a pixel function (fragment → linear
// colour, or colour and coverage: alpha 0 discards the fragment, alpha 1 writes it, and in
// between it is blended over what is there) and the number of varyings it uses. Uniforms (matrices,
// material, lights) are the shader object's own members. The pipeline is a template over the shader
// type, so a shader's functions are called directly, without virtual dispatch.
template <typename S>
concept Shader = requires(const S& shader, const VertexInput& in, const Fragment& fragment) {
    { S::kVaryings } -> std::convertible_to<int>;
    { shader.vertex(in) } -> std::same_as<ClipVertex>;
    requires std::same_as<decltype(shader.pixel(fragment)), Color> ||
        std::same_as<decltype(shader.pixel(fragment)), Vec4>;
};

// Whether the shader's fragments write depth (`bool writes_depth() const`; by default they do):
// blended surfaces do not, so that what is drawn after them still shows through.
template <Shader S>
bool writes_depth(const S& shader) {
    if constexpr (requires { shader.writes_depth(); })
        return shader.writes_depth();
    else
        return true;
}

// Whether every fragment of this draw covers its pixel (`bool always_covers() const`): a shader
// returning a colour does; one returning colour and coverage only if it says so. Such draws,
// when they also write depth, are shaded once per pixel after the depth test (Rasterizer).
template <Shader S>
bool always_covers(const S& shader) {
    if constexpr (std::same_as<decltype(shader.pixel(std::declval<const Fragment&>())), Color>)
        return true;
    else if constexpr (requires { shader.always_covers(); })
        return shader.always_covers();
    else
        return false;
}

// Derivatives cost two more interpolations per pixel, so the rasterizer computes them only for
// shaders that say, with `bool uses_derivatives() const`, that this draw needs them (texture
// filtering does).
template <Shader S>
bool uses_derivatives(const S& shader) {
    if constexpr (requires { shader.uses_derivatives(); })
        return shader.uses_derivatives();
    else
        return false;
}

}  // namespace glint
