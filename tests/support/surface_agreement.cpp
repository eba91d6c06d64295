#include "support/surface_agreement.h"

#include "scene/tessellation.h"
#include "trace/camera_rays.h"

namespace glint::test {

namespace {

// Normals of the same surface agree to float rounding.
bool same_normal(Color a, Color b) { return max_component(glm::abs(a - b)) <= 0.02f; }

Scene with_spheres_tessellated(const Scene& scene) {
    Scene out = scene;
    for (Instance& inst : out.instances) {
        if (inst.kind != ShapeKind::kSphere) continue;
        const TriangleBatch batch = tessellate_instance(scene, inst, Vec3(0.0f), 0.0f).front();
        TriangleMesh mesh;
        mesh.name = inst.name;
        for (const SurfaceVertex& v : batch.vertices) {
            mesh.positions.push_back(v.position);
            mesh.normals.push_back(v.normal);
            mesh.uvs.push_back(v.uv);
        }
        mesh.indices = batch.indices;
        inst.kind = ShapeKind::kMesh;
        inst.shape = uint32_t(out.meshes.size());
        out.meshes.push_back(std::move(mesh));
    }
    return out;
}

std::string describe(Color c) {
    return std::to_string(c.x) + " " + std::to_string(c.y) + " " + std::to_string(c.z);
}

}  // namespace

RasterSurfaceCheck::RasterSurfaceCheck(const Scene& scene)
    : traced_(with_spheres_tessellated(scene)),
      accelerator_(make_accelerator(traced_, AcceleratorKind::kEmbree)) {}

SurfaceAgreement RasterSurfaceCheck::compare(RasterRenderer& raster, const Camera& camera,
                                             int width, int height) const {
    const Image& shown = raster.render(camera, RasterShading::kNormals);
    const CameraRays rays(camera, width, height);
    auto traced = [&](Vec2 film) {
        Hit hit;
        return accelerator_->intersect(rays.generate(film), hit) ? Color(hit.shading_normal)
                                                                 : Color(0.0f);
    };
    SurfaceAgreement out;
    out.pixels = width * height;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const Vec2 centre(float(x) + 0.5f, float(y) + 0.5f);
            const Color raster_normal = shown.at(x, y), traced_normal = traced(centre);
            if (same_normal(raster_normal, traced_normal)) continue;
            ++out.differ;
            // An edge of what the rays see runs within a hair of the centre: a ray beside it
            // sees another surface. The rays form a ring at 1/32 pixel and a 9 × 9 grid within
            // the distance by which snapping corners to 1/256 pixel can move an edge, so that a
            // sliver narrower than that (a face seen almost edge-on) is found too.
            bool beside = false;
            for (int dy = -1; dy <= 1 && !beside; ++dy)
                for (int dx = -1; dx <= 1 && !beside; ++dx)
                    beside = !same_normal(traced_normal,
                                          traced(centre + Vec2(float(dx), float(dy)) / 32.0f));
            for (int dy = -4; dy <= 4 && !beside; ++dy)
                for (int dx = -4; dx <= 4 && !beside; ++dx)
                    beside = !same_normal(traced_normal,
                                          traced(centre + Vec2(float(dx), float(dy)) / 1024.0f));
            ++(beside ? out.edge : out.wrong);
            if (!beside && out.wrong <= 4)
                out.first_wrong += " " + std::to_string(x) + "," + std::to_string(y) + " raster (" +
                                   describe(raster_normal) + ") traced (" +
                                   describe(traced_normal) + ")";
        }
    return out;
}

}  // namespace glint::test
