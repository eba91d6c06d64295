#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "glint/image.h"
#include "glint/scene.h"

#include "glint/export.h"

namespace glint::api {

// How to render: the options of a scene file's "render" object by the same keys and values
// (docs/scene-format.md, `glint render --help`): "integrator", "width", "height", "spp", "seed",
// "max_depth", "aov" ("albedo,normal,depth"), "crop" ("x0,y0,x1,y1"), "mlt/sigma"… Values are
// given as text, as on the command line. Options not given are the scene file's, then glint's.
struct RenderOptions {
    std::map<std::string, std::string> values;
    int threads = 0;  // worker threads; 0: all cores (the image does not depend on it)

    RenderOptions& set(const std::string& key, const std::string& value) {
        values[key] = value;
        return *this;
    }
    RenderOptions& set(const std::string& key, long long value) {
        return set(key, std::to_string(value));
    }
};

// What a render reports while it runs and how it is stopped. Both are called on the thread
// that called render(); `progress` gets the share done in [0, 1], `cancelled` is asked after
// every pass (or round of mutations) and ends the render early, with the image so far.
struct RenderControl {
    std::function<void(double done)> progress;
    std::function<bool()> cancelled;
};

struct RenderResult {
    Image image;
    bool complete = true;  // false when cancelled
    std::string done;      // "12 of 64 passes"
};

// Renders `scene`; the same scene, options and seed give the same image bit for bit, on any
// thread count, and the image `glint render` writes for them. Throws Error for options glint
// does not know or the method does not read, and for what the method cannot render.
GLINT_API RenderResult render(const Scene& scene, const RenderOptions& options = {},
                              const RenderControl& control = {});

}  // namespace glint::api
