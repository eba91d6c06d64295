#include "render/live_view.h"

#include "render/method.h"
#include "render/method_limits.h"
#include "render/render_job.h"

namespace glint {

const Accelerator& LiveView::accelerator(AcceleratorKind kind) {
    if (!accelerator_ || accelerator_kind_ != kind) {
        accelerator_ = make_accelerator(scene_, kind);
        accelerator_kind_ = kind;
    }
    return *accelerator_;
}

LiveFrame LiveView::frame(const RenderSettings& settings, DisplayOutput* display) {
    if (display) display->encoded = false;
    check_camera_supported(scene_.camera, settings.method);
    LiveFrame out;
    if (settings.method == Method::kRaster) return raster_frame(settings, display);
    const MethodInfo& method = method_info(settings.method);
    const Accelerator* accel =
        method.needs_accelerator ? &accelerator(settings.accelerator) : nullptr;
    const uint32_t shares = job_shares(settings);
    const bool passes = method.shares == ShareKind::kPasses;
    if (!passes || !film_ || film_->kind != method.shares || film_->width != settings.width ||
        film_->height != settings.height || film_->shares.count() > shares) {
        film_.emplace(method.shares, settings.width, settings.height, shares);
        film_->content = method.output;
    }
    film_->job_shares = shares;  // a raised pass count goes on from the passes held
    const uint32_t held = uint32_t(film_->shares.count());
    if (!passes || held < shares) {
        const ShareSet next = passes ? ShareSet::range(held, held + 1) : ShareSet::all(shares);
        const ProgressiveOptions progressive;
        RenderStatus status;
        method.render({scene_, settings, nullptr, progressive, next, accel}, *film_, status);
        image_ = film_->image();
    }
    out.image = &image_;
    out.passes = passes ? uint32_t(film_->shares.count()) : 0;
    out.converged = !passes || out.passes >= shares;
    return out;
}

LiveFrame LiveView::raster_frame(const RenderSettings& settings, DisplayOutput* display) {
    if (!raster_) raster_ = std::make_unique<RasterView>(scene_, settings);
    LiveFrame out;
    const int frames = supersampled_frames(settings);
    if (frames == 1) {
        CullStats stats;
        out.image = &raster_->draw(scene_.camera, settings, stats, display);
        out.cull = stats;
        return out;
    }
    // Supersampled: one more frame of the pattern each time, the mean of those so far shown,
    // summed in the order render_raster_view sums them.
    if (raster_frames_ > 0 &&
        (raster_sum_.width != settings.width || raster_sum_.height != settings.height))
        raster_frames_ = 0;
    if (raster_frames_ < frames) {
        const Image& frame = raster_->draw(scene_.camera, settings, raster_stats_, nullptr,
                                           supersample_offset(raster_frames_, frames));
        if (raster_frames_ == 0)
            raster_sum_ = frame;
        else
            for (size_t p = 0; p < frame.pixels.size(); ++p)
                raster_sum_.pixels[p] += frame.pixels[p];
        ++raster_frames_;
        image_ = raster_sum_;
        if (raster_frames_ > 1)
            for (Color& c : image_.pixels) c /= float(raster_frames_);
    }
    out.image = &image_;
    out.cull = raster_stats_;
    out.passes = uint32_t(raster_frames_);
    out.converged = raster_frames_ >= frames;
    return out;
}

}  // namespace glint
