#pragma once

#include <cstdint>

#include "accel/accelerator.h"
#include "film/tone_map.h"
#include "radiosity/radiosity_solver.h"
#include "raster/raster_settings.h"
#include "render/method.h"
#include "trace/aov_renderer.h"
#include "trace/trace_settings.h"
#include "visibility/culler.h"

namespace glint {

// How radiosity's solution is shown (radiosity_views.h).
enum class RadiosityView { kRaster, kRaycast };

inline constexpr NamedValue<RadiosityView> kRadiosityViewNames[] = {
    {"raster", RadiosityView::kRaster}, {"raycast", RadiosityView::kRaycast}};

// How to render a scene: the method and every option of every method, typed, with glint's
// defaults. Read once from the scene file's "render" object and the command line through the
// option table (render_options.h); each layer below gets the part it reads (trace(),
// raster()). It is the job's, not the scene's: one scene can be rendered many ways.
struct RenderSettings {
    Method method = Method::kNormals;
    int width = 640;  // pixels
    int height = 480;
    int samples_per_pixel = 1;  // what it counts is the method's (MethodInfo::samples)
    uint64_t seed = 0;
    int max_depth = 8;
    int light_samples = 16;
    bool next_event = true;
    PixelFilter filter = PixelFilter::kBox;
    SamplerKind sampler = SamplerKind::kSobol;
    AcceleratorKind accelerator = AcceleratorKind::kEmbree;
    RasterShading shading = RasterShading::kPhong;
    bool local_viewer = true;
    FillRule fill_rule = FillRule::kTopLeft;
    ShadowFilter shadows = ShadowFilter::kOff;
    int shadow_map_size = 2048;
    int msaa = 1;  // raster: multisampling's samples per pixel, 1, 2, 4 or 8
    RasterPipeline pipeline = RasterPipeline::kForward;  // raster: forward or deferred shading
    CullLevel cull = CullLevel::kAll;
    bool level_overlay = false;  // raster: portals and anti-portals blended over the frame
    bool level_map = false;      // raster: also make a top-down map of the level (RenderStatus)
    MltSettings mlt;
    RadiositySettings radiosity;
    RadiosityView radiosity_view = RadiosityView::kRaster;
    uint32_t aovs = 0;  // --aov: a set of aov_bit (trace/aov_renderer.h), written with the image
    PixelRect crop;     // --crop: the region of the image rendered and written; whole: all of it
    float exposure = 0.0f;  // stops; PNG only, as the tone map
    ToneMap tone_map = ToneMap::kClamp;

    float ao_radius = 0.0f;  // ao and raster's ao shading; 0: a tenth of the scene's size

    TraceSettings trace() const {
        return {width,      height, samples_per_pixel, seed, max_depth, light_samples,
                next_event, filter, sampler,           mlt,  crop,      ao_radius};
    }
    RasterSettings raster() const {
        return {width,           height,    local_viewer, fill_rule, shadows,
                shadow_map_size, ao_radius, msaa,         pipeline};
    }
};

}  // namespace glint
