#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/diagnostics.h"
#include "core/thread_limit.h"
#include "io/json_scene_loader.h"
#include "render/render_options.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace glint::test {

// ../shared beside the repository, read-only in CI.
inline std::filesystem::path shared_dir() { return GLINT_SHARED_DIR; }
inline std::filesystem::path assets_dir() { return shared_dir() / "assets"; }

#define GLINT_REQUIRE_SHARED()                                 \
    if (!std::filesystem::exists(::glint::test::assets_dir())) \
    GTEST_FAIL() << "missing " << ::glint::test::assets_dir()  \
                 << " (../shared beside the repository)"

// A fresh folder under the system temp dir, removed with the object.
class TempDir {
  public:
    TempDir() {
        path_ = std::filesystem::temp_directory_path() /
                ("glint-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name, const std::string& contents) const {
        std::ofstream(path_ / name, std::ios::binary) << contents;
        return (path_ / name).string();
    }

  private:
    static int& counter() {
        static int n = 0;
        return n;
    }
    std::filesystem::path path_;
};

// A scene together with the settings to render it, as the tests build them (glint keeps the
// two apart: the settings belong to the job).
struct SceneJob : Scene {
    SceneJob() = default;
    SceneJob(Scene scene) : Scene(std::move(scene)) {}  // with glint's default settings
    RenderSettings settings;
};

inline SceneJob scene_from_json(const std::string& json) {
    SceneJob job;
    Diagnostics diagnostics;
    RenderSection section;
    load_json_scene_from_string(json, "test.json", ".", job, diagnostics, &section);
    job.settings = read_render_settings(section);
    return job;
}

// Renders the job on `threads` threads (0: all cores) with the given accelerator.
inline Image render(const SceneJob& job, int threads, Progress* progress,
                    AcceleratorKind accelerator = AcceleratorKind::kEmbree,
                    const ProgressiveOptions& progressive = {}, RenderStatus* status = nullptr) {
    ThreadLimit limit(threads);
    RenderSettings settings = job.settings;
    settings.accelerator = accelerator;
    return glint::render(job, settings, progress, progressive, status);
}

// The GL fog factor (linear, exp, exp²; clamped to [0, 1]) at distance d, in double precision:
// the independent reference the rasterizer's fog is held to.
inline double gl_fog_factor(const FogSettings& fog, double d) {
    double f = 1.0;
    switch (fog.mode) {
        case FogMode::kLinear:
            f = (fog.end - d) / (fog.end - fog.start);
            break;
        case FogMode::kExp:
            f = std::exp(-d * fog.density);
            break;
        case FogMode::kExp2:
            f = std::exp(-std::pow(d * fog.density, 2.0));
            break;
        case FogMode::kNone:
            break;
    }
    return std::clamp(f, 0.0, 1.0);
}

// The InputError message of f(), or "" when it does not throw.
template <typename F>
std::string input_error_of(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

}  // namespace glint::test
