#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

#include "film/tone_map.h"
#include "render/renderer.h"
#include "support/test_support.h"
#include "trace/camera_rays.h"

// Gouraud shading against what a fixed-function OpenGL 2.1 program draws: a ground grid and a
// tessellated sphere under one attenuated point light, with GL-style materials, the local and
// the infinite viewer, and each fog mode. The reference is computed here, in double precision:
// the GL lighting equation at every vertex, clamped, interpolated at the point the pixel's ray
// hits (perspective-correct interpolation is interpolation by that point's barycentrics), and
// fogged by the hit point's eye-plane distance (GL's default fog coordinate, which is linear
// across a triangle, so interpolating it per vertex is exact).

namespace glint {
namespace {

using dvec3 = glm::dvec3;

struct GlLight {
    dvec3 position{1.5, 2.5, 1.5};
    dvec3 attenuation{1.0, 0.2, 0.05};  // constant, linear, quadratic
    double intensity = 1.6;             // GL_DIFFUSE and GL_SPECULAR = intensity · white
    dvec3 ambient{0.05};
};

struct GlMaterial {
    dvec3 emission, ambient, diffuse, specular;
    double shininess;
};

const GlMaterial kGround{dvec3(0.0), dvec3(0.5), dvec3(0.8, 0.7, 0.6), dvec3(0.3), 16.0};
// No GL_EMISSION: glint's emissive surfaces light the others (area lights, in the rasterizer
// too), which GL's emission term does not; an emissive ball lit the ground by up to 0.8 of a
// level here.
const GlMaterial kBall{dvec3(0.0), dvec3(0.3, 0.5, 0.9), dvec3(0.3, 0.5, 0.9), dvec3(0.8), 40.0};
const dvec3 kGlobalAmbient(0.1);

Material to_material(const GlMaterial& gl) {
    Material m;
    m.base_color = Color(gl.diffuse);
    m.ambient = Color(gl.ambient);
    m.diffuse = Color(gl.diffuse);
    m.specular = Color(gl.specular);
    m.shininess = float(gl.shininess);
    m.emission = Color(gl.emission);
    return m;
}

// A (nu × nv)-cell grid of shared vertices over [0, 1]², counter-clockwise seen from where
// ∂p/∂u × ∂p/∂v points.
TriangleMesh grid_mesh(int nu, int nv,
                       const std::function<void(double, double, Vec3&, Vec3&)>& at) {
    TriangleMesh mesh;
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
            Vec3 p, n;
            at(double(i) / nu, double(j) / nv, p, n);
            mesh.positions.push_back(p);
            mesh.normals.push_back(n);
        }
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            uint32_t a = uint32_t(j * (nu + 1) + i), b = a + 1, c = a + uint32_t(nu + 1), d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
        }
    return mesh;
}

struct GlScene {
    test::SceneJob scene;
    std::vector<const GlMaterial*> materials;  // per mesh
};

GlScene make_scene(bool local_viewer, const std::string& fog_json) {
    GlScene gl;
    gl.scene = test::scene_from_json(R"({
        "render": {"width": 96, "height": 72, "integrator": "raster", "shading": "gouraud",
                   "local_viewer": )" +
                                     std::string(local_viewer ? "true" : "false") + R"(},
        "camera": {"eye": [0, 2.2, 5], "look_at": [0, 0.6, 0], "fov": 45, "near": 0.1, "far": 50},
        "ambient": [0.1, 0.1, 0.1],
        "lights": [{"type": "point", "position": [1.5, 2.5, 1.5], "intensity": 1.6,
                    "attenuation": [1, 0.2, 0.05], "ambient": [0.05, 0.05, 0.05]}],
        "fog": )" + fog_json + "}");
    Scene& scene = gl.scene;
    // Ground: 24 × 24 cells over [−4, 4]², normal up; the grid's u × v must point up, so u runs
    // along +x and v along −z.
    scene.meshes.push_back(grid_mesh(24, 24, [](double u, double v, Vec3& p, Vec3& n) {
        p = Vec3(float(-4.0 + 8.0 * u), 0.0f, float(4.0 - 8.0 * v));
        n = Vec3(0, 1, 0);
    }));
    // Sphere of radius 0.8 at (0, 0.8, 0) like gluSphere: 32 slices, 16 stacks, smooth normals.
    scene.meshes.push_back(grid_mesh(32, 16, [](double u, double v, Vec3& p, Vec3& n) {
        double phi = 2.0 * kPi * u, theta = kPi * v;
        dvec3 d(std::sin(theta) * std::cos(phi), -std::cos(theta),
                -std::sin(theta) * std::sin(phi));
        n = Vec3(d);
        p = Vec3(dvec3(0, 0.8, 0) + 0.8 * d);
    }));
    for (const GlMaterial* m : {&kGround, &kBall}) {
        Instance inst;
        inst.shape = int32_t(scene.instances.size());
        inst.material = scene.add_material(to_material(*m));
        scene.instances.push_back(inst);
        gl.materials.push_back(m);
    }
    return gl;
}

// The GL 2.1 lighting equation at one vertex (two-sided lighting off; every triangle here faces
// the camera), clamped to [0, 1] as GL clamps vertex colours.
dvec3 gl_vertex_color(const GlMaterial& m, dvec3 p, dvec3 n, dvec3 to_viewer) {
    GlLight light;
    dvec3 to_light = light.position - p;
    double d = glm::length(to_light);
    dvec3 l = to_light / d;
    double attenuation =
        1.0 / (light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d);
    double n_dot_l = std::max(0.0, glm::dot(n, l));
    dvec3 c = m.emission + kGlobalAmbient * m.ambient +
              attenuation * (light.ambient * m.ambient + n_dot_l * light.intensity * m.diffuse);
    if (n_dot_l > 0.0) {
        double n_dot_h = std::max(0.0, glm::dot(n, glm::normalize(l + to_viewer)));
        c += attenuation * light.intensity * m.specular * std::pow(n_dot_h, m.shininess);
    }
    return glm::clamp(c, 0.0, 1.0);
}

struct Hit {
    double t, b1, b2;  // distance and the barycentrics of corners 1 and 2
    size_t mesh, triangle;
};

// Möller–Trumbore in double precision, over every triangle: the nearest hit.
std::optional<Hit> nearest_hit(const Scene& scene, dvec3 origin, dvec3 direction) {
    std::optional<Hit> best;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const TriangleMesh& mesh = scene.meshes[m];
        for (size_t t = 0; t < mesh.triangle_count(); ++t) {
            dvec3 a(mesh.positions[mesh.indices[3 * t]]),
                b(mesh.positions[mesh.indices[3 * t + 1]]),
                c(mesh.positions[mesh.indices[3 * t + 2]]);
            dvec3 e1 = b - a, e2 = c - a, pv = glm::cross(direction, e2);
            double det = glm::dot(e1, pv);
            if (std::fabs(det) < 1e-14) continue;
            dvec3 tv = origin - a, qv = glm::cross(tv, e1);
            double u = glm::dot(tv, pv) / det, v = glm::dot(direction, qv) / det;
            double dist = glm::dot(e2, qv) / det;
            if (u < 0.0 || v < 0.0 || u + v > 1.0 || dist <= 1e-9) continue;
            if (!best || dist < best->t) best = Hit{dist, u, v, m, t};
        }
    }
    return best;
}

// The fraction of pixels whose 8-bit value is within `levels` of the GL reference in every
// channel.
double fraction_matching_gl(const GlScene& gl, const Image& image, int levels = 1) {
    const test::SceneJob& scene = gl.scene;
    const int width = scene.settings.width, height = scene.settings.height;
    std::vector<uint8_t> bytes = to_linear_rgb8(image);
    CameraRays rays(scene.camera, width, height);
    const dvec3 eye(scene.camera.eye());
    const dvec3 forward = -glm::normalize(dvec3(scene.camera.world_from_view[2]));
    size_t matching = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            Ray r = rays.generate(Vec2(x + 0.5f, y + 0.5f));
            dvec3 direction = glm::normalize(dvec3(r.direction));
            dvec3 expected(0.0);  // the background
            if (auto hit = nearest_hit(scene, eye, direction)) {
                const TriangleMesh& mesh = scene.meshes[hit->mesh];
                const GlMaterial& m = *gl.materials[hit->mesh];
                const double b[3] = {1.0 - hit->b1 - hit->b2, hit->b1, hit->b2};
                expected = dvec3(0.0);
                for (int k = 0; k < 3; ++k) {
                    uint32_t i = mesh.indices[3 * hit->triangle + size_t(k)];
                    dvec3 p(mesh.positions[i]);
                    dvec3 to_viewer =
                        scene.settings.local_viewer ? glm::normalize(eye - p) : -forward;
                    expected += b[k] * gl_vertex_color(m, p, dvec3(mesh.normals[i]), to_viewer);
                }
                dvec3 p = eye + hit->t * direction;
                double f = test::gl_fog_factor(scene.fog, glm::dot(p - eye, forward));
                expected = f * expected + (1.0 - f) * dvec3(scene.fog.color);
            }
            bool ok = true;
            for (int c = 0; c < 3; ++c) {
                int want = int(std::floor(expected[c] * 255.0 + 0.5));
                int got = bytes[3 * (size_t(y) * size_t(width) + size_t(x)) + size_t(c)];
                ok = ok && std::abs(got - want) <= levels;
            }
            matching += ok;
        }
    return double(matching) / double(width * height);
}

TEST(RasterGl, GouraudMatchesFixedFunctionGlWithEveryViewerAndFog) {
    for (bool local_viewer : {true, false})
        for (const char* fog :
             {R"({"mode": "none"})",
              R"({"mode": "linear", "distance": "view", "evaluation": "coordinate",
                                    "start": 2, "end": 12, "color": [0.6, 0.65, 0.7]})",
              R"({"mode": "exp", "distance": "view", "evaluation": "coordinate",
                                    "density": 0.15, "color": [0.6, 0.65, 0.7]})",
              R"({"mode": "exp2", "distance": "view", "evaluation": "coordinate",
                                    "density": 0.12, "color": [0.6, 0.65, 0.7]})"}) {
            SCOPED_TRACE(std::string(local_viewer ? "local viewer, " : "infinite viewer, ") + fog);
            GlScene gl = make_scene(local_viewer, fog);
            const Image image = render(gl.scene, 0, nullptr);
            const double identical = fraction_matching_gl(gl, image, 0);
            std::printf("identical 8-bit pixels: %.4f\n", identical);
            EXPECT_GE(identical, 0.999);
            EXPECT_EQ(fraction_matching_gl(gl, image), 1.0);
        }
}

// The infinite viewer changes the specular highlights: the test above can tell them apart.
TEST(RasterGl, LocalAndInfiniteViewerDiffer) {
    GlScene local = make_scene(true, R"({"mode": "none"})");
    GlScene infinite = make_scene(false, R"({"mode": "none"})");
    EXPECT_LT(fraction_matching_gl(local, render(infinite.scene, 0, nullptr)), 0.99);
}

}  // namespace
}  // namespace glint
