#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "film/image.h"
#include "film/tone_map.h"
#include "raster/area_light_shading.h"
#include "raster/deferred_lighting.h"
#include "raster/frame_buffer.h"
#include "raster/g_buffer.h"
#include "raster/raster_settings.h"
#include "raster/rasterizer.h"
#include "raster/shadow_maps.h"
#include "scene/scene.h"
#include "scene/tessellation.h"
#include "shading/environment_light.h"
#include "shading/fog_context.h"
#include "shading/image_based_lighting.h"
#include "shading/mip_texture.h"

namespace glint {

// The 8-bit display encoding of a frame, made while it is drawn: `encoded` says whether it was
// (only radiance frames are; the others are left to DisplayEncoder::encode).
struct DisplayOutput {
    const DisplayEncoder* encoder;
    std::vector<uint8_t>* bytes;
    bool encoded = false;
};

// Draws every instance of a scene with the software rasterizer: one draw call per instance and
// material, unlit materials with the unlit shader, one-sided materials back-face culled; the
// phong shading forward or deferred (RasterSettings::pipeline), blended surfaces always forward,
// after the opaque ones and the background. The
// emissive triangles light the scene as area lights (diffuse reflection, in closed form), and
// every light casts shadows from shadow maps when the settings ask (blended surfaces cast
// none); no reflections.
// What does not depend on the camera — the shapes' triangles placed in world space (mirrored
// instances re-wound, T-junctions between the instances that do not move split, subdivided for
// vertex fog) and the textures' mipmaps — is built once, so a real-time loop pays per frame
// only for drawing; infinite planes, tessellated around the eye, and instances whose transform
// changed since are the exceptions. The scene must outlive the renderer.
class RasterRenderer {
  public:
    RasterRenderer(const Scene& scene, const RasterSettings& settings);

    // A frame of the scene seen from `camera`; valid until the next call. With `draw`, only the
    // instances it marks (visibility culling's verdict, one entry per instance). With `display`,
    // a radiance frame is also encoded for a window, tile by tile as it is drawn. `subpixel`
    // moves the point each pixel samples off its centre (in pixels, within ±½): supersampling.
    const Image& render(const Camera& camera, RasterShading shading,
                        const std::vector<uint8_t>* draw = nullptr,
                        DisplayOutput* display = nullptr, Vec2 subpixel = Vec2(0.0f));
    // Frames of another size or multisampling from now on (the placed triangles are kept).
    void resize(int width, int height, int msaa);
    // The triangles each instance is drawn with (infinite planes: their grid around the eye).
    std::vector<uint32_t> triangle_counts() const;
    // The last frame's shadow maps.
    const ShadowMaps& shadow_maps() const { return shadows_; }
    // What the last deferred frame's light culling left to shade.
    const LightCullingStats& light_culling() const { return light_culling_; }

  private:
    struct PreparedInstance {
        const Instance* instance;
        std::vector<TriangleBatch> batches;  // in world space; empty for planes
        Mat4 placed_with;                    // the transform `batches` were placed with
        Bounds3 bounds;                      // of `batches`; empty for planes
        // Planes: this frame's triangles, frame_batches_[first, first + count).
        size_t frame_first = 0, frame_count = 0;
    };
    // Places again what moved, and tessellates the planes around this frame's eye: those drawn,
    // or with shadows all of them.
    void prepare_frame(const Camera& camera, const std::vector<uint8_t>* draw, bool all);
    void update_shadows(const Camera& camera);
    void draw_batch(const TriangleBatch& batch, const Camera& camera, RasterShading shading,
                    const SceneFog* fog);
    // The built-in shaders' uniforms for one material (null: for the lighting pass).
    ShaderUniforms uniforms(const Camera& camera, const Material* material) const;
    // Tessellates an instance and places it in world space with its current transform (one
    // that moved: its T-junctions with the rest stay as they are).
    void place(PreparedInstance& prepared) const;
    void subdivide_for_fog(TriangleBatch& batch) const;

    const Scene& scene_;
    RasterSettings settings_;
    std::vector<MipTexture> mips_;
    std::vector<RasterAreaLight> area_lights_;
    EnvironmentLight environment_;
    std::unique_ptr<ImageBasedLighting> image_based_lighting_;  // with an environment map
    std::vector<PreparedInstance> instances_;
    std::vector<std::pair<float, uint32_t>> order_;  // per frame: squared distance, instance
    std::deque<TriangleBatch> frame_batches_;  // per frame: the planes' (a deque: they stay put)
    // Counts placements since construction: with the planes' triangles, the shadow casters'
    // state.
    uint64_t placements_ = 0;
    ShadowMaps shadows_;
    const ShadowMaps* frame_shadows_ = nullptr;  // this frame's: null without shadows
    Mat4 subpixel_shift_{1.0f};                  // this frame's, applied to clip positions
    float ao_radius_ = 1.0f;                     // the ao shading's (ambient_occlusion_radius)
    Image occlusion_;                            // the ao shading's result, swapped into the frame
    // Deferred shading: whether this frame's opaque draws fill the G-buffer, and whether it
    // keeps the layers some materials need (needs_g_buffer_layers).
    bool deferred_ = false;
    bool g_buffer_layers_ = false;
    GBuffer g_buffer_;
    LightCullingStats light_culling_;
    FrameBuffer target_;
    Rasterizer rasterizer_;
};

// One frame from the scene's own camera.
Image render_raster(const Scene& scene, const RasterSettings& settings, RasterShading shading);

}  // namespace glint
