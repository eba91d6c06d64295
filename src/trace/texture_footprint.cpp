#include "trace/texture_footprint.h"

#include <cmath>

namespace glint {

SceneMipmaps::SceneMipmaps(const Scene& scene) {
    mips_.resize(scene.textures.size());
    for (size_t i = 0; i < scene.textures.size(); ++i)
        if (int32_t(i) != scene.environment.map && scene.textures[i].sampler.mipmaps)
            mips_[i] = std::make_unique<MipTexture>(scene.textures[i]);
}

namespace {

// ½·log2(texel area / world area) of the hit's triangle for one texture reference, or NaN where
// it has none (not a mesh, no coordinates, a degenerate triangle).
float texel_density_bias(const Scene& scene, const Hit& hit, const TextureRef& ref,
                         const Texture& base) {
    const Instance& inst = scene.instances[hit.instance];
    if (inst.kind != ShapeKind::kMesh) return NAN;
    const TriangleMesh& mesh = scene.meshes[inst.shape];
    const std::vector<Vec2>& uvs = ref.uv_set == 1 ? mesh.uvs1 : mesh.uvs;
    if (uvs.empty()) return NAN;
    const uint32_t* idx = &mesh.indices[3 * size_t(hit.primitive)];
    const Transform& t = inst.world_from_object;
    const Vec3 p0 = t.point(mesh.positions[idx[0]]);
    const float world = glm::length(
        glm::cross(t.point(mesh.positions[idx[1]]) - p0, t.point(mesh.positions[idx[2]]) - p0));
    const Vec2 a = uvs[idx[1]] - uvs[idx[0]], b = uvs[idx[2]] - uvs[idx[0]];
    // The transform scales texture-space areas by its 2×2 part's determinant.
    const Mat3& m = ref.uv_transform;
    const float scale = std::fabs(m[0][0] * m[1][1] - m[1][0] * m[0][1]);
    const float texels =
        std::fabs(a.x * b.y - a.y * b.x) * scale * float(base.width) * float(base.height);
    if (!(world > 0.0f) || !(texels > 0.0f)) return NAN;
    return 0.5f * std::log2(texels / world);
}

}  // namespace

SurfaceTexels cone_texels(const Scene& scene, const SceneMipmaps& mips, const Material& m,
                          const Hit& hit, Vec3 d, const RayCone& cone) {
    if (!cone.present() || !(cone.width > 0.0f))
        return surface_texels(m, scene.textures, hit.surface);
    const float cos_view = std::fabs(glm::dot(hit.geometric_normal, d));
    const float footprint = std::log2(cone.width) - std::log2(std::max(cos_view, 1e-4f));
    return read_surface_texels(m, hit.surface.color, [&](const TextureRef& ref, Vec4 fallback) {
        if (ref.texture < 0) return fallback;
        const Vec3 st = ref.uv_transform * Vec3(hit.surface.uv[ref.uv_set == 1 ? 1 : 0], 1.0f);
        if (!is_finite(st)) return fallback;
        const MipTexture* texture = mips[size_t(ref.texture)];
        if (!texture) return sample_texture(scene.textures[size_t(ref.texture)], Vec2(st));
        const float bias = texel_density_bias(scene, hit, ref, texture->levels()[0]);
        return texture->sample(Vec2(st), std::isfinite(bias) ? bias + footprint : 0.0f);
    });
}

}  // namespace glint
