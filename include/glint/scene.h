#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "glint/export.h"

namespace glint::api {

using Vec3 = std::array<float, 3>;

enum class Projection { kPerspective, kOrthographic, kEquirectangular };

// The camera, placed by its eye, a point it looks at and its up direction.
struct Camera {
    Vec3 eye{0.0f, 0.0f, 5.0f};
    Vec3 target{0.0f, 0.0f, 0.0f};
    Vec3 up{0.0f, 1.0f, 0.0f};
    Projection projection = Projection::kPerspective;
    float fov_degrees = 45.0f;     // vertical; perspective
    float ortho_height = 2.0f;     // the view's height in scene units; orthographic
    float aperture_radius = 0.0f;  // thin lens; 0 is a pinhole
    float focus_distance = 1.0f;   // of the plane in focus, along the view direction
    float near_clip = 0.01f, far_clip = 10000.0f;

    Camera& look_at(Vec3 from, Vec3 to, Vec3 up_direction = {0.0f, 1.0f, 0.0f}) {
        eye = from;
        target = to;
        up = up_direction;
        return *this;
    }
};

// The values of a material an embedding program edits most; setting one keeps the material's
// textures and every other value (glTF layers, classic terms). `metallic_roughness` chooses
// glTF's model for the physically based methods (docs/scene-format.md).
struct Material {
    std::string name;
    Vec3 base_color{0.8f, 0.8f, 0.8f};  // linear RGB
    Vec3 emission{0.0f, 0.0f, 0.0f};    // radiance
    float metallic = 0.0f, roughness = 1.0f;
    float transmission = 0.0f, ior = 1.5f;
    bool metallic_roughness = true;
};

// A scene: loaded from a file (glint JSON, glTF/GLB, OBJ, PLY, pbrt-v4) or built. Copies are
// deep; a scene is not shared between threads while one of them edits it.
class GLINT_API Scene {
  public:
    Scene();  // empty: no objects, the default material, the default camera
    ~Scene();
    Scene(const Scene&);
    Scene& operator=(const Scene&);
    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;

    // Throws Error naming the file and place for anything it cannot read.
    static Scene load(const std::string& path);
    static Scene built_in();  // glint's default scene
    // What loading warned about (unsupported features, by name), one line each.
    const std::vector<std::string>& warnings() const;

    Camera camera() const;
    void set_camera(const Camera& camera);

    size_t material_count() const;
    Material material(size_t index) const;
    void set_material(size_t index, const Material& material);
    size_t add_material(const Material& material);

    // A triangle mesh placed as it is: positions x, y, z per vertex; three indices per
    // triangle (counter-clockwise is the front); normals (x, y, z) and texture coordinates
    // (u, v) per vertex, or empty. Throws Error for sizes that do not match, indices out of
    // range or a material that does not exist. Returns the object's index.
    size_t add_mesh(std::span<const float> positions, std::span<const uint32_t> indices,
                    size_t material, std::span<const float> normals = {},
                    std::span<const float> uvs = {});
    // A point light radiating `intensity` × colour (W/sr) in every direction.
    void add_point_light(Vec3 position, Vec3 color, float intensity);
    // The radiance of rays that leave the scene (a light for the physically based methods).
    void set_background(Vec3 radiance);
    size_t object_count() const;

    struct Impl;
    Impl& impl() { return *impl_; }
    const Impl& impl() const { return *impl_; }

  private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace glint::api
