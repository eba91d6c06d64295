#include "radiosity/patch_mesh.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "scene/tessellation.h"
#include "shading/classic_shading.h"

namespace glint {

namespace {

// Spheres as 24 × 12 facets: round enough for diffuse light, few enough patches.
constexpr int kSphereColumns = 24;

// What radiosity keeps of a material: every surface is a perfect diffuse reflector of its
// diffuse colour (the base colour for metallic-roughness materials), at most 0.999 so that
// shooting always converges.
Color diffuse_reflectance(const Material& m, Color texel) {
    Color albedo = (m.metallic_roughness ? m.base_color : m.diffuse) * texel;
    return glm::clamp(albedo, 0.0f, 0.999f);
}

struct WorldVertex {
    Vec3 position;
    SurfaceCoordinates surface;
};

// Far beyond the 8,564 patches of the Cornell box's default (2.4 s); 32,008 took 51 s.
constexpr size_t kMaxPatches = 100000;

class PatchBuilder {
  public:
    PatchBuilder(const Scene& scene, float patch_size, PatchMesh& out)
        : scene_(scene), patch_size_(patch_size), out_(out) {}

    // Splits one world-space triangle into n² patches on a barycentric grid.
    void add_triangle(const WorldVertex v[3], int32_t material_index) {
        Vec3 e0 = v[1].position - v[0].position, e1 = v[2].position - v[0].position;
        float longest = std::max(
            {glm::length(e0), glm::length(e1), glm::length(v[2].position - v[1].position)});
        // Slivers (a sphere's poles) have no area to speak of, and a normal that rounding
        // decides: they would only be dark specks.
        if (!(glm::length(glm::cross(e0, e1)) > 1e-4f * longest * longest)) return;
        // Clamped as a float: a tiny patch size must not overflow the conversion.
        const int n = int(std::clamp(std::ceil(longest / patch_size_), 1.0f, 1024.0f));
        if (out_.cells.size() + size_t(n) * size_t(n) > kMaxPatches)
            throw InputError(
                "", "radiosity",
                fmt::format("a patch size of {:g} makes more than {}", patch_size_, kMaxPatches) +
                    " patches (form factors cost patches squared); give a larger "
                    "patch size");
        const Material& m = scene_.materials[size_t(material_index)];
        auto at = [&](int i, int j) {  // grid point i steps along e0, j along e1
            float a = float(i) / float(n), b = float(j) / float(n);
            auto mix = [&](auto x0, auto x1, auto x2) {
                return (1.0f - a - b) * x0 + a * x1 + b * x2;
            };
            SurfaceCoordinates s;
            for (int set = 0; set < 2; ++set)
                s.uv[set] = mix(v[0].surface.uv[set], v[1].surface.uv[set], v[2].surface.uv[set]);
            s.color = mix(v[0].surface.color, v[1].surface.color, v[2].surface.color);
            return WorldVertex{v[0].position + a * e0 + b * e1, s};
        };
        out_.sources.push_back(
            {{v[0].position, v[1].position, v[2].position}, n, uint32_t(out_.cells.size())});
        for (int j = 0; j < n; ++j)
            for (int i = 0; i + j < n; ++i) {
                out_.cells.push_back(
                    add_patch(at(i, j), at(i + 1, j), at(i, j + 1), m, material_index));
                if (i + j + 1 < n)
                    out_.cells.push_back(
                        add_patch(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), m, material_index));
            }
    }

  private:
    // The new patch triangle's index, or −1 when rounding left it no area.
    int32_t add_patch(WorldVertex a, WorldVertex b, WorldVertex c, const Material& m,
                      int32_t material_index) {
        Vec3 cross = glm::cross(b.position - a.position, c.position - a.position);
        float twice_area = glm::length(cross);
        if (!(twice_area > 0.0f)) return -1;
        const uint32_t triangle = uint32_t(out_.front.size());
        out_.triangles.insert(out_.triangles.end(), {a.position, b.position, c.position});
        SurfaceCoordinates at;
        for (int set = 0; set < 2; ++set)
            at.uv[set] = (a.surface.uv[set] + b.surface.uv[set] + c.surface.uv[set]) / 3.0f;
        at.color = (a.surface.color + b.surface.color + c.surface.color) / 3.0f;
        Patch p;
        p.corners[0] = a.position;
        p.corners[1] = b.position;
        p.corners[2] = c.position;
        p.centroid = (a.position + b.position + c.position) / 3.0f;
        p.normal = cross / twice_area;
        p.area = 0.5f * twice_area;
        p.reflectance = diffuse_reflectance(m, base_color_texel(m, scene_.textures, at));
        p.emission = m.emission;
        p.material = material_index;
        p.triangle = triangle;
        p.back = false;
        out_.front.push_back(int32_t(out_.patches.size()));
        out_.patches.push_back(p);
        if (m.one_sided) {  // its back is invisible: nothing to light there
            out_.back.push_back(-1);
            return int32_t(triangle);
        }
        Patch q = p;
        std::swap(q.corners[1], q.corners[2]);
        q.normal = -p.normal;
        q.emission = m.two_sided_emission ? m.emission : Color(0.0f);
        q.back = true;
        out_.back.push_back(int32_t(out_.patches.size()));
        out_.patches.push_back(q);
        return int32_t(triangle);
    }

    const Scene& scene_;
    float patch_size_;
    PatchMesh& out_;
};

}  // namespace

float default_patch_size(const Scene& scene) {
    Bounds3 b = scene.finite_bounds();
    Vec3 extent = b.max - b.min;
    float side = std::max({extent.x, extent.y, extent.z});
    return side > 0.0f && std::isfinite(side) ? side / 12.0f : 1.0f;
}

PatchMesh build_patch_mesh(const Scene& scene, float patch_size) {
    PatchMesh mesh;
    PatchBuilder builder(scene, patch_size, mesh);
    Bounds3 bounds = scene.finite_bounds();
    bool bounded = bounds.min.x <= bounds.max.x;
    Vec3 center = bounded ? 0.5f * (bounds.min + bounds.max) : Vec3(0.0f);
    float extent = bounded ? glm::length(bounds.max - bounds.min) : 10.0f;
    for (const Instance& inst : scene.instances)
        for (TriangleBatch& batch :
             tessellate_instance(scene, inst, center, extent, kSphereColumns)) {
            place_in_world(batch, inst.world_from_object);
            for (size_t i = 0; i + 2 < batch.indices.size(); i += 3) {
                WorldVertex v[3];
                for (int k = 0; k < 3; ++k) {
                    const SurfaceVertex& in = batch.vertices[batch.indices[i + size_t(k)]];
                    v[k] = {in.position, {{in.uv, in.uv1}, Vec4(in.color, in.alpha)}};
                }
                builder.add_triangle(v, batch.material);
            }
        }
    return mesh;
}

}  // namespace glint
