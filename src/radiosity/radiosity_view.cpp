#include "radiosity/radiosity_view.h"

#include "core/error.h"
#include "raster/frame_buffer.h"
#include "raster/rasterizer.h"
#include "trace/camera_ray_image.h"

namespace glint {

namespace {

// Shows each vertex's colour, interpolated: Gouraud shading of a solution that is already light.
struct VertexColorShader {
    static constexpr int kVaryings = 3;
    Mat4 clip_from_world;
    ClipVertex vertex(const VertexInput& in) const {
        return {clip_from_world * Vec4(in.position, 1.0f), {{in.color.x, in.color.y, in.color.z}}};
    }
    Color pixel(const Fragment& f) const {
        return Color(f.varyings.v[0], f.varyings.v[1], f.varyings.v[2]);
    }
};

}  // namespace

RadiosityView parse_radiosity_view(const std::string& name, const std::string& file,
                                   const std::string& place) {
    if (name == "raster") return RadiosityView::kRaster;
    if (name == "raycast") return RadiosityView::kRaycast;
    throw InputError(file, place, "unknown radiosity view '" + name + "' (raster, raycast)");
}

Color radiosity_at(const PatchMesh& mesh, const RadiositySolution& solution, const Hit& hit) {
    int32_t index = hit.front_face ? mesh.front[hit.primitive] : mesh.back[hit.primitive];
    if (index < 0) return Color(0.0f);  // the back of a one-sided surface
    const Patch& p = mesh.patches[size_t(index)];
    // Barycentric coordinates of the hit by sub-triangle areas (the hit lies in the plane).
    Vec3 n = glm::cross(p.corners[1] - p.corners[0], p.corners[2] - p.corners[0]);
    float inv = 1.0f / glm::dot(n, n);
    float b1 = glm::dot(glm::cross(hit.position - p.corners[0], p.corners[2] - p.corners[0]), n),
          b2 = glm::dot(glm::cross(p.corners[1] - p.corners[0], hit.position - p.corners[0]), n);
    b1 = std::clamp(b1 * inv, 0.0f, 1.0f);
    b2 = std::clamp(b2 * inv, 0.0f, 1.0f - b1);
    const auto& c = solution.corner_radiance[size_t(index)];
    return (1.0f - b1 - b2) * c[0] + b1 * c[1] + b2 * c[2];
}

Image draw_radiosity(const Scene& scene, const PatchMesh& mesh, const RadiositySolution& solution) {
    const RenderSettings& s = scene.settings;
    std::vector<VertexInput> vertices;
    vertices.reserve(3 * mesh.patches.size());
    for (size_t i = 0; i < mesh.patches.size(); ++i) {
        const Patch& p = mesh.patches[i];
        for (int k = 0; k < 3; ++k)
            vertices.push_back(
                {p.corners[k], p.normal, Vec2(0.0f), solution.corner_radiance[i][size_t(k)]});
    }
    std::vector<uint32_t> indices(vertices.size());
    for (uint32_t i = 0; i < indices.size(); ++i) indices[i] = i;
    FrameBuffer target(s.width, s.height, s.background);
    Rasterizer rasterizer(target);
    const float aspect = float(s.width) / float(s.height);
    // Each patch faces one way; the patch of the other side is drawn where that side is seen.
    rasterizer.draw(
        VertexColorShader{scene.camera.clip_from_view(aspect) * scene.camera.view_from_world()},
        DrawMesh{&vertices, &indices}, CullMode::kBack);
    return std::move(target.color);
}

Image raycast_radiosity(const Scene& scene, const PatchMesh& mesh,
                        const RadiositySolution& solution, const Accelerator& patches,
                        int threads) {
    return render_camera_rays(scene, threads, nullptr, ImageContent::kRadiance,
                              [&](const Ray& ray, Rng&) {
                                  Hit hit;
                                  if (!patches.intersect(ray, hit))
                                      return scene.settings.background;
                                  return radiosity_at(mesh, solution, hit);
                              });
}

}  // namespace glint
