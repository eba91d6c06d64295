#include "glint/render.h"

#include <optional>

#include "api/api_errors.h"
#include "api/scene_impl.h"
#include "core/progress.h"
#include "core/thread_limit.h"
#include "render/render_options.h"
#include "render/renderer.h"

namespace glint::api {

namespace {

// The scene file's settings, then `options` over them through the one option table, so that
// a key means here what it means in a file and on the command line.
RenderSettings settings_for(const Scene::Impl& scene, const RenderOptions& options) {
    RenderSettings settings = read_render_settings(scene.render);
    for (const auto& [key, value] : options.values) {
        const RenderOption* found = nullptr;
        for (const RenderOption& option : render_options())
            if (option.key && key == option.key) found = &option;
        if (!found) throw InputError("", key, "unknown render option (see `glint render --help`)");
        found->set(settings, OptionInput(value, key));
    }
    for (const auto& [key, value] : options.values)
        for (const RenderOption& option : render_options())
            if (option.key && key == option.key && !method_reads(settings, option))
                throw InputError("", key,
                                 std::string("not used by integrator '") +
                                     method_info(settings.method).name + "'");
    return settings;
}

Image to_api_image(const RenderOutput& output) {
    std::vector<std::string> channels{"R", "G", "B"};
    for (const ImageLayer& layer : output.layers)
        for (size_t c = 0; c < layer.channels.size(); ++c)
            channels.push_back(layer.channel_name(c));
    const glint::Image& colour = output.image;
    Image image(colour.width, colour.height, channels);
    const size_t n = channels.size();
    std::vector<float>& values = image.values();
    for (size_t i = 0; i < colour.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c) values[i * n + size_t(c)] = colour.pixels[i][c];
    size_t first = 3;
    for (const ImageLayer& layer : output.layers) {
        const size_t k = layer.channels.size();
        for (size_t i = 0; i < colour.pixels.size(); ++i)
            for (size_t c = 0; c < k; ++c) values[i * n + first + c] = layer.values[i * k + c];
        first += k;
    }
    return image;
}

}  // namespace

RenderResult render(const Scene& scene, const RenderOptions& options,
                    const RenderControl& control) {
    return with_errors([&] {
        if (options.threads < 0) throw InputError("", "threads", "must not be negative");
        const RenderSettings settings = settings_for(scene.impl(), options);
        ThreadLimit threads(options.threads);
        std::optional<Progress> progress;
        if (control.progress) progress.emplace(control.progress);
        ProgressiveOptions progressive;
        if (control.cancelled) progressive.stop_requested = control.cancelled;
        RenderStatus status;
        const RenderOutput output = render_with_aovs(
            scene.impl().scene, settings, progress ? &*progress : nullptr, progressive, &status);
        if (control.progress && status.complete) control.progress(1.0);
        return RenderResult{to_api_image(output), status.complete, status.done};
    });
}

}  // namespace glint::api
