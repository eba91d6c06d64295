#pragma once

#include "raster/builtin_shaders.h"
#include "raster/g_buffer.h"
#include "raster/vertex_fog.h"
#include "shading/fog_context.h"

namespace glint {

// The deferred pipeline's geometry pass: PhongShader's varyings, and after them the fog value
// FoggedShader would carry, interpolated alike; stores in the G-buffer what PhongShader's
// pixel function lights, so that the lighting pass (deferred_lighting.h) gives its colour.
struct GBufferShader {
    static constexpr int kVaryings = PhongShader::kVaryings + 1;
    static_assert(kVaryings <= kMaxVaryings);
    ShaderUniforms u;
    const SceneFog* fog = nullptr;  // the scene's, when it has fog

    ClipVertex vertex(const VertexInput& in) const {
        ClipVertex out = PhongShader{u}.vertex(in);
        out.varyings.v[kVaryings - 1] =
            fog ? carried_fog(*fog->context.settings, fog->view, u.world_position(in)) : 0.0f;
        return out;
    }
    bool uses_derivatives() const { return u.textured(); }
    bool always_covers() const { return u.always_covers(); }
    // Without a G-buffer, only the coverage.
    Vec4 pixel(const Fragment& f) const {
        return Vec4(Color(0.0f), coverage(*u.material, u.texels(f, 10).alpha));
    }
    Vec4 pixel(const Fragment& f, GBuffer& g, size_t at) const {
        const float* v = f.varyings.v;
        Vec3 n(v[3], v[4], v[5]);
        const float len = glm::length(n);
        if (len > 0.0f) n /= len;
        const SurfaceTexels t = u.texels(f, 10);
        const float covered = coverage(*u.material, t.alpha);
        if (!(covered > 0.0f)) return Vec4(0.0f);
        const Vec4 tangent(v[6], v[7], v[8], v[9] < 0.0f ? -1.0f : 1.0f);
        const SurfaceNormals normals = surface_normals(n, tangent, t);
        g.store(at, uint32_t(u.material - u.scene->materials.data()), Vec3(v[0], v[1], v[2]),
                f.front_facing ? normals : normals.flipped(), t, v[kVaryings - 1]);
        return Vec4(Color(0.0f), covered);
    }
};

}  // namespace glint
