#pragma once

#include <cstdint>

#include "core/parallel.h"
#include "film/film.h"
#include "trace/camera_rays.h"
#include "trace/sample_stream.h"
#include "trace/trace_settings.h"

namespace glint {

// The one pixel loop of the ray methods: pass `pass` of the image, one camera sample per pixel.
// Each pixel's numbers come from its own SampleStream (settings.sampler, seed, pixel, pass); the
// first two place the sample around the pixel centre with the filter's density, the rest are
// the integrator's. `radiance(ray, samples, stream)` gives the sample's value; `stream` is an
// index unique to this pixel and pass, for integrators that draw from an Rng of their own. Tiles
// run in parallel and every pixel is written by one thread, so the pass does not depend on the
// thread count. Only settings.region is rendered; its pixels are what they are in the whole.
template <typename Radiance>
void render_pixel_pass(const CameraRays& camera, const TraceSettings& settings, uint32_t pass,
                       Film& film, Radiance&& radiance) {
    Image& image = film.samples();
    const uint64_t pixels = uint64_t(settings.width) * uint64_t(settings.height);
    const PixelRect region = region_of(settings.region, settings.width, settings.height);
    parallel_for_tiles(
        settings.width, settings.height, 16,
        [&](const Tile& tile) {
            for (int y = tile.y0; y < tile.y1; ++y)
                for (int x = tile.x0; x < tile.x1; ++x) {
                    if (!region.contains(x, y)) continue;
                    const uint64_t pixel = uint64_t(y) * uint64_t(settings.width) + uint64_t(x);
                    SampleStream samples(settings.sampler, settings.seed, pixel, pass, pixels);
                    Vec2 position = Vec2(float(x) + 0.5f, float(y) + 0.5f) +
                                    sample_filter_offset(film.filter(), samples.next_2d());
                    const Vec2 lens = camera.uses_lens() ? samples.next_2d() : Vec2(0.5f);
                    image.at(x, y) = radiance(camera.generate(position, lens), samples,
                                              uint64_t(pass) * pixels + pixel);
                }
        },
        [](int64_t, int64_t) {});
}

}  // namespace glint
