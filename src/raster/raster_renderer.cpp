#include "raster/raster_renderer.h"

#include "core/error.h"
#include "raster/builtin_shaders.h"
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
               CullMode cull) {
    rasterizer.draw(S{u}, DrawMesh{&batch.vertices, &batch.indices}, cull);
}

}  // namespace

Image render_raster(const Scene& scene, RasterShading shading) {
    const RenderSettings& settings = scene.settings;
    FrameBuffer target(settings.width, settings.height,
                       shading == RasterShading::kPhong || shading == RasterShading::kGouraud ||
                               shading == RasterShading::kUnlit ||
                               shading == RasterShading::kAmbient
                           ? settings.background
                           : Color(0.0f));
    if (shading == RasterShading::kNormals) target.color.content = ImageContent::kNormal;
    if (shading == RasterShading::kDepth) target.color.content = ImageContent::kDepth;
    Rasterizer rasterizer(target);
    const Camera& camera = scene.camera;
    Mat4 view_from_world = camera.view_from_world();
    Mat4 clip_from_world =
        camera.clip_from_view(float(settings.width) / float(settings.height)) * view_from_world;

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
                             &scene};
            // A mirroring transform turns counter-clockwise into clockwise: re-wind so that the
            // front face stays the one the normal points to.
            if (t.flips_handedness())
                for (size_t i = 0; i < batch.indices.size(); i += 3)
                    std::swap(batch.indices[i + 1], batch.indices[i + 2]);
            CullMode cull = material.one_sided ? CullMode::kBack : CullMode::kNone;
            RasterShading mode = shading;
            if (material.unlit &&
                (mode == RasterShading::kPhong || mode == RasterShading::kGouraud))
                mode = RasterShading::kUnlit;
            switch (mode) {
                case RasterShading::kPhong:
                    draw_with<PhongShader>(rasterizer, u, batch, cull);
                    break;
                case RasterShading::kGouraud:
                    draw_with<GouraudShader>(rasterizer, u, batch, cull);
                    break;
                case RasterShading::kUnlit:
                    draw_with<UnlitShader>(rasterizer, u, batch, cull);
                    break;
                case RasterShading::kAmbient:
                    draw_with<AmbientShader>(rasterizer, u, batch, cull);
                    break;
                case RasterShading::kNormals:
                    draw_with<NormalsShader>(rasterizer, u, batch, cull);
                    break;
                case RasterShading::kDepth:
                    draw_with<DepthShader>(rasterizer, u, batch, cull);
                    break;
                case RasterShading::kUv:
                    draw_with<UvShader>(rasterizer, u, batch, cull);
                    break;
            }
        }
    }
    return std::move(target.color);
}

}  // namespace glint
