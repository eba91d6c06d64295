#include "render/radiosity_views.h"

#include "shading/environment_light.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/core.h>

#include "radiosity/radiosity_lookup.h"
#include "raster/frame_buffer.h"
#include "raster/rasterizer.h"
#include "trace/pixel_loop.h"
#include "trace/progressive_renderer.h"

namespace glint {

namespace {

// Draws each tessellated triangle whole — they share their edges exactly, so there are no cracks
// where neighbours were split into different grids — and finds, per pixel, the patch under it
// from the triangle's own coordinates: the vertex attributes carry (u, v) = the corner's grid
// coordinates in uv and the triangle's number in colour.x, as custom attributes do in a GPU
// shader. The colour is then the patch's corner radiances interpolated, as Gouraud shading of
// the patches would give.
struct PatchLookupShader {
    static constexpr int kVaryings = 3;
    Mat4 clip_from_world;
    const PatchMesh* mesh;
    const RadiositySolution* solution;
    bool back;  // this pass draws the back sides (the triangles wound the other way)
    ClipVertex vertex(const VertexInput& in) const {
        return {clip_from_world * Vec4(in.position, 1.0f), {{in.uv.x, in.uv.y, in.color.x}}};
    }
    Color pixel(const Fragment& f) const {
        const PatchMesh::Source& source = mesh->sources[size_t(std::lround(f.varyings.v[2]))];
        const int n = source.n;
        const float x = std::clamp(f.varyings.v[0], 0.0f, 1.0f) * float(n);
        const float y = std::clamp(f.varyings.v[1], 0.0f, 1.0f) * float(n);
        int j = std::clamp(int(y), 0, n - 1), i = std::clamp(int(x), 0, n - 1 - j);
        float fx = x - float(i), fy = y - float(j);
        const bool upper = fx + fy > 1.0f && i + j + 1 < n;
        // Weights of the cell's corners in the order the patch has them.
        float w[3] = {1.0f - fx - fy, fx, fy};
        if (upper) w[0] = 1.0f - fy, w[1] = fx + fy - 1.0f, w[2] = 1.0f - fx;
        int32_t triangle = mesh->cells[source.first_cell + cell_index(n, i, j, upper)];
        if (triangle < 0) return Color(0.0f);
        int32_t patch = back ? mesh->back[size_t(triangle)] : mesh->front[size_t(triangle)];
        if (patch < 0) return Color(0.0f);
        const auto& c = solution->corner_radiance[size_t(patch)];
        if (back) std::swap(w[1], w[2]);  // the back patch winds the other way
        return std::max(w[0], 0.0f) * c[0] + std::max(w[1], 0.0f) * c[1] +
               std::max(w[2], 0.0f) * c[2];
    }
};

}  // namespace

Image draw_radiosity(const Scene& scene, int width, int height, const PatchMesh& mesh,
                     const RadiositySolution& solution) {
    std::vector<VertexInput> vertices;
    vertices.reserve(3 * mesh.sources.size());
    const Vec2 grid[3] = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
    for (size_t t = 0; t < mesh.sources.size(); ++t)
        for (int k = 0; k < 3; ++k)
            vertices.push_back(
                {mesh.sources[t].corners[k], Vec3(0, 0, 1), grid[k], Color(float(t), 0, 0)});
    // Front sides first, then back sides (wound the other way) of the surfaces that have them:
    // the depth test keeps the first of equal depths, so at a silhouette edge the unlit inside of
    // a closed object never shows through the lit face in front of it.
    std::vector<uint32_t> front, back;
    for (uint32_t t = 0; t < mesh.sources.size(); ++t) {
        front.insert(front.end(), {3 * t, 3 * t + 1, 3 * t + 2});
        back.insert(back.end(), {3 * t, 3 * t + 2, 3 * t + 1});
    }
    FrameBuffer target(width, height, scene.background);
    Rasterizer rasterizer(target);
    rasterizer.set_projection(scene.camera.projection == Projection::kOrthographic);
    const float aspect = float(width) / float(height);
    const Mat4 clip_from_world =
        scene.camera.clip_from_view(aspect) * scene.camera.view_from_world();
    rasterizer.draw(PatchLookupShader{clip_from_world, &mesh, &solution, false},
                    DrawMesh{&vertices, &front}, CullMode::kBack);
    rasterizer.draw(PatchLookupShader{clip_from_world, &mesh, &solution, true},
                    DrawMesh{&vertices, &back}, CullMode::kBack);
    rasterizer.finish();
    return std::move(target.color);
}

Image raycast_radiosity(const Scene& scene, const TraceSettings& settings, const PatchMesh& mesh,
                        const RadiositySolution& solution, const Accelerator& patches) {
    CameraRays camera(scene.camera, settings.width, settings.height);
    Film film(settings.width, settings.height, settings.filter);
    const EnvironmentLight environment(scene);
    auto pass = [&](uint32_t index) -> const Image& {
        render_pixel_pass(camera, settings, index, film,
                          [&](const Ray& ray, SampleStream&, uint64_t) {
                              Hit hit;
                              if (!patches.intersect(ray, hit))
                                  return environment.radiance(ray.direction);
                              return radiosity_at(mesh, solution, hit);
                          });
        return film.samples();
    };
    PartialFilm passes(ShareKind::kPasses, settings.width, settings.height,
                       uint32_t(settings.samples_per_pixel));
    render_passes(passes, ShareSet::all(passes.job_shares), pass, nullptr, {});
    return passes.image();
}

void render_radiosity_view(const RenderRequest& request, PartialFilm& film, RenderStatus& status) {
    const Scene& scene = request.scene;
    const RadiositySettings& settings = request.settings.radiosity;
    const float patch_size =
        settings.patch_size > 0.0f ? settings.patch_size : default_patch_size(scene);
    PatchMesh mesh = build_patch_mesh(scene, patch_size);
    Scene patches = patch_scene(mesh);
    std::unique_ptr<Accelerator> accelerator =
        make_accelerator(patches, request.settings.accelerator);
    RadiositySolution solution = solve_radiosity(
        mesh, scene, *accelerator, settings, request.progress, request.progressive.stop_requested);
    status.complete = !solution.stopped;
    status.done = fmt::format("{} shots, residual {:.3g}", solution.shots, solution.residual);
    status.report =
        fmt::format("radiosity: {} patches (size {:.4g}), {} shots, residual {:.3g}{}, {:.2f} s",
                    mesh.patches.size(), patch_size, solution.shots, solution.residual,
                    solution.converged ? ""
                    : solution.stopped ? " (stopped)"
                                       : " (stopped at max_shots)",
                    solution.seconds);
    const Image image =
        request.settings.radiosity_view == RadiosityView::kRaster
            ? draw_radiosity(scene, request.settings.width, request.settings.height, mesh, solution)
            : raycast_radiosity(scene, request.settings.trace(), mesh, solution, *accelerator);
    for (uint32_t band : request.shares.shares()) film.add_band(band, image);
}

}  // namespace glint
