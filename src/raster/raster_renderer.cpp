#include "raster/raster_renderer.h"

#include <algorithm>
#include <functional>

#include "core/error.h"
#include "core/fnv1a.h"
#include "raster/builtin_shaders.h"
#include "raster/deferred_lighting.h"
#include "raster/fog_tessellation.h"
#include "raster/fogged_shader.h"
#include "raster/g_buffer_shader.h"
#include "raster/screen_space_ao.h"
#include "scene/t_junctions.h"
#include "shading/ambient_occlusion.h"

namespace glint {

namespace {

template <typename S>
void draw_with(Rasterizer& rasterizer, const ShaderUniforms& u, const TriangleBatch& batch,
               CullMode cull, const SceneFog* fog) {
    DrawMesh mesh{&batch.vertices, &batch.indices};
    if (fog)
        rasterizer.draw(FoggedShader<S>{S{u}, fog}, mesh, cull);
    else
        rasterizer.draw(S{u}, mesh, cull);
}

// Background pixels (nothing drawn) show the environment map along their centre's direction,
// when there is one, and get the fog of an infinitely distant point when the scene asks for fog
// on the background. With several samples, so do the samples where nothing was drawn, and the
// pixel is resolved again.
void paint_background(FrameBuffer& target, const Tile& tile, const Mat4& world_from_clip, Vec3 eye,
                      const EnvironmentLight& environment, const SceneFog* fog) {
    for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x) {
            const size_t at = size_t(y) * size_t(target.width()) + size_t(x);
            if (!target.any_sample_empty(at)) continue;
            // The pixel's direction: its centre un-projected from the near plane.
            Vec2 ndc(2.0f * (float(x) + 0.5f) / float(target.width()) - 1.0f,
                     1.0f - 2.0f * (float(y) + 0.5f) / float(target.height()));
            Vec4 near_point = world_from_clip * Vec4(ndc, -1.0f, 1.0f);
            Vec3 direction = glm::normalize(Vec3(near_point) / near_point.w - eye);
            const bool mapped = environment.view().has_map();
            const Color sky = mapped ? environment.radiance(direction) : Color(0.0f);
            auto paint = [&](Color c) {
                if (mapped) c = sky;
                return fog ? fog->on_background(c, eye, direction) : c;
            };
            if (target.samples == 1) {
                target.color.pixels[at] = paint(target.color.pixels[at]);
                continue;
            }
            for (int s = 0; s < target.samples; ++s)
                if (target.depth_plane(s)[at] == 0.0f)
                    target.color_plane(s)[at] = paint(target.color_plane(s)[at]);
            target.resolve(at);
        }
}

Vec3 batch_center(const TriangleBatch& batch) {
    Bounds3 b;
    for (const SurfaceVertex& v : batch.vertices) b.grow(v.position);
    return b.empty() ? Vec3(0.0f) : b.center();
}

}  // namespace

RasterRenderer::RasterRenderer(const Scene& scene, const RasterSettings& settings)
    : scene_(scene),
      settings_(settings),
      environment_(scene),
      target_(settings.width, settings.height, Color(0.0f), settings.msaa),
      rasterizer_(target_, Rasterizer::kDefaultTileSize, settings.fill_rule) {
    mips_.reserve(scene.textures.size());
    for (const Texture& t : scene.textures) mips_.emplace_back(t);
    area_lights_ = raster_area_lights(collect_emissive_triangles(scene), mips_);
    ao_radius_ = ambient_occlusion_radius(scene, settings.ao_radius);
    g_buffer_layers_ = std::any_of(scene.materials.begin(), scene.materials.end(),
                                   [](const Material& m) { return needs_g_buffer_layers(m); });
    if (environment_.view().has_map())
        image_based_lighting_ = std::make_unique<ImageBasedLighting>(environment_.view());
    instances_.reserve(scene.instances.size());
    std::vector<TriangleBatch*> still;  // the instances that do not move, placed together
    for (const Instance& inst : scene.instances) {
        PreparedInstance& prepared = instances_.emplace_back(PreparedInstance{&inst, {}, {}, {}});
        if (inst.kind == ShapeKind::kPlane) continue;
        prepared.placed_with = inst.world_from_object.matrix;
        prepared.batches = tessellate_instance(scene, inst, Vec3(0.0f), 0.0f);
        for (TriangleBatch& batch : prepared.batches) {
            place_in_world(batch, inst.world_from_object);
            if (!inst.dynamic) still.push_back(&batch);
        }
    }
    split_t_junctions(still);
    for (PreparedInstance& prepared : instances_)
        for (TriangleBatch& batch : prepared.batches) {
            subdivide_for_fog(batch);
            for (const SurfaceVertex& v : batch.vertices) prepared.bounds.grow(v.position);
        }
}

void RasterRenderer::place(PreparedInstance& prepared) const {
    prepared.placed_with = prepared.instance->world_from_object.matrix;
    prepared.batches = tessellate_instance(scene_, *prepared.instance, Vec3(0.0f), 0.0f);
    prepared.bounds = Bounds3{};
    for (TriangleBatch& batch : prepared.batches) {
        place_in_world(batch, prepared.instance->world_from_object);
        subdivide_for_fog(batch);
        for (const SurfaceVertex& v : batch.vertices) prepared.bounds.grow(v.position);
    }
}

void RasterRenderer::subdivide_for_fog(TriangleBatch& batch) const {
    // In world space, after the T-junctions are split: edges that two meshes share are then
    // split at the same points.
    const FogSettings& fog = scene_.fog;
    if (fog.mode != FogMode::kNone && fog.evaluation != FogEvaluation::kPixel)
        subdivide(batch, fog.vertex_tessellation);
}

void RasterRenderer::resize(int width, int height, int msaa) {
    if (width == settings_.width && height == settings_.height && msaa == settings_.msaa) return;
    settings_.width = width;
    settings_.height = height;
    settings_.msaa = msaa;
    target_ = FrameBuffer(width, height, Color(0.0f), msaa);
}

std::vector<uint32_t> RasterRenderer::triangle_counts() const {
    std::vector<uint32_t> counts;
    for (const PreparedInstance& prepared : instances_) {
        uint32_t n = prepared.instance->kind == ShapeKind::kPlane ? 2 * 64 * 64 : 0;
        for (const TriangleBatch& batch : prepared.batches) n += uint32_t(batch.indices.size() / 3);
        counts.push_back(n);
    }
    return counts;
}

const Image& RasterRenderer::render(const Camera& camera, RasterShading shading,
                                    const std::vector<uint8_t>* draw, DisplayOutput* display,
                                    Vec2 subpixel) {
    const RasterSettings& settings = settings_;
    const bool lit = shading == RasterShading::kPhong || shading == RasterShading::kGouraud ||
                     shading == RasterShading::kUnlit || shading == RasterShading::kAmbient;
    const Color clear = lit ? scene_.background : Color(0.0f);
    target_.color.content = shading == RasterShading::kNormals ? ImageContent::kNormal
                            : shading == RasterShading::kDepth ? ImageContent::kDepth
                                                               : ImageContent::kRadiance;
    const float aspect = float(settings.width) / float(settings.height);
    SceneFog scene_fog(scene_, camera, aspect);
    rasterizer_.set_projection(camera.projection == Projection::kOrthographic);
    // x' = x + Δ·w moves every projected point by Δ in normalised device coordinates.
    subpixel_shift_ = Mat4(1.0f);
    subpixel_shift_[3][0] = 2.0f * subpixel.x / float(settings.width);
    subpixel_shift_[3][1] = -2.0f * subpixel.y / float(settings.height);
    const SceneFog* fog = lit && scene_fog.enabled() ? &scene_fog : nullptr;
    // Blended batches wait until everything opaque is drawn, then go back to front by their
    // centres' distance (the order within a batch is its own).
    std::vector<std::pair<float, const TriangleBatch*>> blended;
    const Vec3 eye = camera.eye();
    order_.clear();
    frame_batches_.clear();
    const bool shadowed = settings.shadows != ShadowFilter::kOff &&
                          (!scene_.lights.empty() || !area_lights_.empty()) &&
                          (shading == RasterShading::kPhong || shading == RasterShading::kGouraud);
    prepare_frame(camera, draw, shadowed);
    if (shadowed) update_shadows(camera);
    frame_shadows_ = shadowed ? &shadows_ : nullptr;
    deferred_ = settings.pipeline == RasterPipeline::kDeferred &&
                shading == RasterShading::kPhong && target_.samples == 1;
    // Opaque instances go nearest first, so that the depth test rejects what they hide before
    // it is shaded (by the distance from the eye to their bounds; ties keep the scene's order).
    for (size_t i = 0; i < instances_.size(); ++i) {
        if (draw && !(*draw)[i]) continue;
        const Bounds3& b = instances_[i].bounds;
        const Vec3 outside = glm::max(glm::max(b.min - eye, eye - b.max), Vec3(0.0f));
        order_.emplace_back(b.empty() ? 0.0f : glm::dot(outside, outside), uint32_t(i));
    }
    std::stable_sort(order_.begin(), order_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    // Per-vertex fog split for this eye, where the scene asks (the copies live for the frame).
    const bool refined = fog && scene_.fog.mode != FogMode::kNone &&
                         scene_.fog.evaluation != FogEvaluation::kPixel &&
                         scene_.fog.vertex_tolerance > 0.0f;
    auto for_fog = [&](const TriangleBatch& batch) -> const TriangleBatch& {
        if (!refined) return batch;
        return frame_batches_.emplace_back(
            refine_for_vertex_fog(batch, scene_.fog, fog->view, scene_.fog.vertex_tolerance));
    };
    for (const auto& [distance, i] : order_) {
        const PreparedInstance& prepared = instances_[i];
        if (prepared.instance->kind != ShapeKind::kPlane) {
            for (const TriangleBatch& placed : prepared.batches) {
                const TriangleBatch& batch = for_fog(placed);
                if (scene_.materials[size_t(batch.material)].alpha_mode == AlphaMode::kBlend) {
                    blended.emplace_back(glm::length(batch_center(batch) - eye), &batch);
                    continue;
                }
                draw_batch(batch, camera, shading, fog);
            }
            continue;
        }
        for (size_t b = prepared.frame_first; b < prepared.frame_first + prepared.frame_count; ++b)
            draw_batch(for_fog(frame_batches_[b]), camera, shading, fog);
    }
    // Each tile, once drawn, gets its background and, when asked, its display bytes, while it is
    // in cache; blended surfaces are drawn over the background, in a pass of their own.
    const bool painted = fog || (lit && environment_.view().has_map());
    const Mat4 world_from_clip = glm::inverse(subpixel_shift_ * scene_fog.view.clip_from_world);
    // Ambient occlusion is made from the finished frame's normals and depth.
    const bool occlusion = shading == RasterShading::kAo;
    const bool encoded = display && target_.color.content == ImageContent::kRadiance && !occlusion;
    if (encoded) display->bytes->resize(target_.color.pixels.size() * 3);
    auto finished = [&](bool paint, bool encode) {
        return [=, this, &camera](const Tile& tile) {
            if (paint && painted)
                paint_background(target_, tile, world_from_clip, camera.eye(), environment_, fog);
            if (!encode) return;
            for (int y = tile.y0; y < tile.y1; ++y) {
                const size_t at = size_t(y) * size_t(target_.width()) + size_t(tile.x0);
                display->encoder->encode_radiance(&target_.color.pixels[at].x,
                                                  size_t(tile.x1 - tile.x0) * 3,
                                                  display->bytes->data() + 3 * at);
            }
        };
    };
    const bool last = blended.empty();
    if (deferred_) {
        g_buffer_.resize(target_.pixel_count(), g_buffer_layers_);
        target_.g_buffer = &g_buffer_;
        rasterizer_.finish(&clear);
        target_.g_buffer = nullptr;
        light_g_buffer(g_buffer_, uniforms(camera, nullptr), fog, target_,
                       finished(true, encoded && last), &light_culling_);
        deferred_ = false;  // blended surfaces are drawn forward
    } else {
        rasterizer_.finish(&clear, finished(true, encoded && last));
    }
    if (!last) {
        std::stable_sort(blended.begin(), blended.end(),
                         [](const auto& a, const auto& b) { return a.first > b.first; });
        for (const auto& [distance, batch] : blended) draw_batch(*batch, camera, shading, fog);
        rasterizer_.finish(nullptr, finished(false, encoded));
    }
    if (display) display->encoded = encoded;
    if (occlusion) {
        screen_space_ambient_occlusion(target_, camera, aspect, ao_radius_, occlusion_);
        std::swap(target_.color.pixels, occlusion_.pixels);
    }
    return target_.color;
}

void RasterRenderer::prepare_frame(const Camera& camera, const std::vector<uint8_t>* draw,
                                   bool all) {
    for (size_t i = 0; i < instances_.size(); ++i) {
        if (!all && draw && !(*draw)[i]) continue;
        PreparedInstance& prepared = instances_[i];
        if (prepared.instance->kind != ShapeKind::kPlane) {
            if (prepared.instance->world_from_object.matrix != prepared.placed_with) {
                place(prepared);
                ++placements_;
            }
            continue;
        }
        // The rasterizer reads a draw's triangles when the frame is finished: they stay in
        // frame_batches_ until the next frame.
        prepared.frame_first = frame_batches_.size();
        for (TriangleBatch& batch :
             tessellate_instance(scene_, *prepared.instance, camera.eye(), camera.far_clip)) {
            place_in_world(batch, prepared.instance->world_from_object);
            subdivide_for_fog(batch);
            frame_batches_.emplace_back(std::move(batch));
        }
        prepared.frame_count = frame_batches_.size() - prepared.frame_first;
    }
}

void RasterRenderer::update_shadows(const Camera& camera) {
    std::vector<ShadowCaster> casters;
    Bounds3 bounds;
    bool unbounded = false;
    // The casters' state: what was placed, and the planes' triangles around this eye.
    Fnv1a state;
    state.value(placements_);
    auto casts = [&](const TriangleBatch& batch) {
        return scene_.materials[size_t(batch.material)].alpha_mode != AlphaMode::kBlend;
    };
    for (const PreparedInstance& prepared : instances_) {
        for (const TriangleBatch& batch : prepared.batches)
            if (casts(batch)) casters.push_back({&batch, prepared.bounds});
        bounds.grow(prepared.bounds);
        for (size_t b = prepared.frame_first; b < prepared.frame_first + prepared.frame_count;
             ++b) {
            const TriangleBatch& batch = frame_batches_[b];
            unbounded = true;
            state.values(batch.vertices);
            if (casts(batch)) casters.push_back({&batch, Bounds3{}});
        }
    }
    // An area light's maps from just in front of its centre: its own surface, edge-on there,
    // stays behind them.
    // Only the most powerful cast shadows (kMaxShadowedAreaLights).
    std::vector<SoftShadowSource> soft;
    std::vector<float> power;
    for (const RasterAreaLight& light : area_lights_) {
        soft.push_back({light.center + light.normal * (1e-3f * light.radius), light.radius,
                        light.two_sided ? Vec3(0.0f) : light.normal});
        power.push_back(max_component(light.radiance) * light.radius * light.radius);
    }
    if (soft.size() > kMaxShadowedAreaLights) {
        std::vector<float> sorted = power;
        std::nth_element(sorted.begin(), sorted.begin() + (kMaxShadowedAreaLights - 1),
                         sorted.end(), std::greater<float>());
        const float threshold = sorted[kMaxShadowedAreaLights - 1];
        size_t kept = 0;
        for (size_t k = 0; k < soft.size(); ++k)
            if (power[k] < threshold || kept++ >= kMaxShadowedAreaLights) soft[k].radius = 0.0f;
    }
    shadows_.update(scene_.lights, soft, casters, state.hash(), bounds, unbounded, camera,
                    float(settings_.width) / float(settings_.height), settings_.shadows,
                    settings_.shadow_map_size);
}

void RasterRenderer::draw_batch(const TriangleBatch& batch, const Camera& camera,
                                RasterShading shading, const SceneFog* fog) {
    const Material& material = scene_.materials[size_t(batch.material)];
    const ShaderUniforms u = uniforms(camera, &material);
    CullMode cull = material.one_sided ? CullMode::kBack : CullMode::kNone;
    if (deferred_) {
        rasterizer_.draw(GBufferShader{u, fog}, {&batch.vertices, &batch.indices}, cull);
        return;
    }
    if (material.unlit && (shading == RasterShading::kPhong || shading == RasterShading::kGouraud))
        shading = RasterShading::kUnlit;
    switch (shading) {
        case RasterShading::kPhong:
            draw_with<PhongShader>(rasterizer_, u, batch, cull, fog);
            break;
        case RasterShading::kGouraud:
            draw_with<GouraudShader>(rasterizer_, u, batch, cull, fog);
            break;
        case RasterShading::kUnlit:
            draw_with<UnlitShader>(rasterizer_, u, batch, cull, fog);
            break;
        case RasterShading::kAmbient:
            draw_with<AmbientShader>(rasterizer_, u, batch, cull, fog);
            break;
        case RasterShading::kNormals:
        case RasterShading::kAo:
            draw_with<NormalsShader>(rasterizer_, u, batch, cull, nullptr);
            break;
        case RasterShading::kDepth:
            draw_with<DepthShader>(rasterizer_, u, batch, cull, nullptr);
            break;
        case RasterShading::kUv:
            draw_with<UvShader>(rasterizer_, u, batch, cull, nullptr);
            break;
    }
}

ShaderUniforms RasterRenderer::uniforms(const Camera& camera, const Material* material) const {
    const float aspect = float(settings_.width) / float(settings_.height);
    ShaderUniforms u{
        subpixel_shift_ * camera.clip_from_view(aspect) * Mat4(Mat3(camera.view_from_world())),
        camera.eye(),
        material,
        &scene_,
        &mips_,
        settings_.local_viewer ? Vec3(0.0f) : glm::normalize(Vec3(camera.world_from_view[2])),
        image_based_lighting_.get(),
        material && !has_textures(*material)};
    u.shadows = frame_shadows_;
    u.area_lights = &area_lights_;
    u.plain = material && u.untextured && !material->metallic_roughness && !material->unlit &&
              !image_based_lighting_ && area_lights_.empty();
    return u;
}

Image render_raster(const Scene& scene, const RasterSettings& settings, RasterShading shading) {
    RasterRenderer renderer(scene, settings);
    return renderer.render(scene.camera, shading);
}

}  // namespace glint
