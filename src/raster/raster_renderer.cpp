#include "raster/raster_renderer.h"

#include "core/error.h"
#include "raster/builtin_shaders.h"
#include "raster/fogged_shader.h"
#include "raster/rasterizer.h"
#include "raster/scene_geometry.h"

namespace glint {

RasterShading parse_raster_shading(const std::string& name, const std::string& file,
                                   const std::string& place) {
    struct Named {
        const char* name;
        RasterShading shading;
    };
    static const Named kNames[] = {{"phong", RasterShading::kPhong},
                                   {"gouraud", RasterShading::kGouraud},
                                   {"unlit", RasterShading::kUnlit},
                                   {"ambient", RasterShading::kAmbient},
                                   {"normals", RasterShading::kNormals},
                                   {"depth", RasterShading::kDepth},
                                   {"uv", RasterShading::kUv}};
    for (const Named& n : kNames)
        if (name == n.name) return n.shading;
    throw InputError(
        file, place,
        "unknown shading '" + name + "' (phong, gouraud, unlit, ambient, normals, depth, uv)");
}

namespace {

template <typename S>
void draw_with(Rasterizer& rasterizer, const ShaderUniforms& u, const RasterBatch& batch,
               CullMode cull, const SceneFog* fog) {
    DrawMesh mesh{&batch.vertices, &batch.indices};
    if (fog)
        rasterizer.draw(FoggedShader<S>{S{u}, fog}, mesh, cull);
    else
        rasterizer.draw(S{u}, mesh, cull);
}

// Background pixels (nothing drawn, depth still 1) get the fog of an infinitely distant point
// when the scene asks for fog on the background.
void fog_background(FrameBuffer& target, const SceneFog& fog) {
    const Mat4 world_from_clip = glm::inverse(fog.view.clip_from_world);
    for (int y = 0; y < target.height(); ++y)
        for (int x = 0; x < target.width(); ++x) {
            if (target.depth[size_t(y) * size_t(target.width()) + size_t(x)] < 1.0f) continue;
            // The pixel's direction: its centre un-projected from the near plane.
            Vec2 ndc(2.0f * (float(x) + 0.5f) / float(target.width()) - 1.0f,
                     1.0f - 2.0f * (float(y) + 0.5f) / float(target.height()));
            Vec4 near_point = world_from_clip * Vec4(ndc, -1.0f, 1.0f);
            Vec3 direction = glm::normalize(Vec3(near_point) / near_point.w - fog.view.eye);
            target.color.at(x, y) =
                fog.on_background(target.color.at(x, y), fog.view.eye, direction);
        }
}

}  // namespace

Image render_raster(const Scene& scene, RasterShading shading) {
    const RenderSettings& settings = scene.settings;
    const bool lit = shading == RasterShading::kPhong || shading == RasterShading::kGouraud ||
                     shading == RasterShading::kUnlit || shading == RasterShading::kAmbient;
    FrameBuffer target(settings.width, settings.height, lit ? settings.background : Color(0.0f));
    if (shading == RasterShading::kNormals) target.color.content = ImageContent::kNormal;
    if (shading == RasterShading::kDepth) target.color.content = ImageContent::kDepth;
    Rasterizer rasterizer(target);
    const Camera& camera = scene.camera;
    const float aspect = float(settings.width) / float(settings.height);
    Mat4 view_from_world = camera.view_from_world();
    Mat4 clip_from_world = camera.clip_from_view(aspect) * view_from_world;
    SceneFog scene_fog(scene, aspect);
    const SceneFog* fog = lit && scene_fog.enabled() ? &scene_fog : nullptr;
    std::vector<MipTexture> mips;
    mips.reserve(scene.textures.size());
    for (const Texture& t : scene.textures) mips.emplace_back(t);
    const bool vertex_fog =
        fog && scene.fog.mode != FogMode::kNone && scene.fog.evaluation != FogEvaluation::kPixel;

    for (const Instance& inst : scene.instances) {
        const Transform& t = inst.world_from_object;
        for (RasterBatch& batch : tessellate_instance(scene, inst, camera.eye(), camera.far_clip)) {
            const Material& material = scene.materials[size_t(batch.material)];
            ShaderUniforms u{clip_from_world * t.matrix,
                             t.matrix,
                             Mat3(glm::transpose(t.inverse)),
                             view_from_world,
                             camera.eye(),
                             &material,
                             &scene,
                             &mips};
            // A mirroring transform turns counter-clockwise into clockwise: re-wind so that the
            // front face stays the one the normal points to.
            if (t.flips_handedness())
                for (size_t i = 0; i < batch.indices.size(); i += 3)
                    std::swap(batch.indices[i + 1], batch.indices[i + 2]);
            if (vertex_fog) subdivide(batch, scene.fog.vertex_tessellation);
            CullMode cull = material.one_sided ? CullMode::kBack : CullMode::kNone;
            RasterShading mode = shading;
            if (material.unlit &&
                (mode == RasterShading::kPhong || mode == RasterShading::kGouraud))
                mode = RasterShading::kUnlit;
            switch (mode) {
                case RasterShading::kPhong:
                    draw_with<PhongShader>(rasterizer, u, batch, cull, fog);
                    break;
                case RasterShading::kGouraud:
                    draw_with<GouraudShader>(rasterizer, u, batch, cull, fog);
                    break;
                case RasterShading::kUnlit:
                    draw_with<UnlitShader>(rasterizer, u, batch, cull, fog);
                    break;
                case RasterShading::kAmbient:
                    draw_with<AmbientShader>(rasterizer, u, batch, cull, fog);
                    break;
                case RasterShading::kNormals:
                    draw_with<NormalsShader>(rasterizer, u, batch, cull, nullptr);
                    break;
                case RasterShading::kDepth:
                    draw_with<DepthShader>(rasterizer, u, batch, cull, nullptr);
                    break;
                case RasterShading::kUv:
                    draw_with<UvShader>(rasterizer, u, batch, cull, nullptr);
                    break;
            }
        }
    }
    if (fog) fog_background(target, scene_fog);
    return std::move(target.color);
}

}  // namespace glint
