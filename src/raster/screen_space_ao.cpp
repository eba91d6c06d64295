#include "raster/screen_space_ao.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/frame.h"
#include "core/sobol.h"
#include "shading/sampling.h"

namespace glint {

namespace {

constexpr int kDirections = 8, kSteps = 8, kPattern = 4;

// Where pixels are: the camera's axes and the view's extent per unit of depth (perspective) or
// absolute (orthographic).
struct PixelRays {
    Vec3 eye, right, up, forward;
    bool orthographic;
    float half_width, half_height;  // per unit depth in perspective
    float near, far;
    int width, height;

    Vec3 point(float x, float y, float depth) const {
        const float nx = 2.0f * x / float(width) - 1.0f, ny = 1.0f - 2.0f * y / float(height);
        const float scale = orthographic ? 1.0f : depth;
        return eye + forward * depth + right * (nx * half_width * scale) +
               up * (ny * half_height * scale);
    }
    // The pixel (x, y) a point projects to and its depth along the view axis; false behind.
    bool project(Vec3 p, float& x, float& y, float& depth) const {
        const Vec3 d = p - eye;
        depth = glm::dot(d, forward);
        if (!(depth > 0.0f)) return false;
        const float scale = orthographic ? 1.0f : depth;
        x = (glm::dot(d, right) / (half_width * scale) + 1.0f) * 0.5f * float(width);
        y = (1.0f - glm::dot(d, up) / (half_height * scale)) * 0.5f * float(height);
        return x >= 0.0f && y >= 0.0f && x < float(width) && y < float(height);
    }
    // The depth along the view axis a depth-buffer value stands for (DepthKey); 0: nothing.
    float depth_of(float key) const {
        if (!(key > 0.0f)) return 0.0f;
        if (!orthographic) return 1.0f / key;
        const float z_ndc = (0.75f - key) * 4.0f;
        return near + 0.5f * (z_ndc + 1.0f) * (far - near);
    }
};

// The directions, cosine-weighted about +z: the first kDirections Sobol points.
struct Directions {
    Vec3 d[kDirections];
    Directions() {
        for (int i = 0; i < kDirections; ++i)
            d[i] = sample_cosine_hemisphere(Vec2(float(sobol_dimension0(uint32_t(i))) * 0x1p-32f,
                                                 float(sobol_dimension1(uint32_t(i))) * 0x1p-32f));
    }
};
const Directions kHemisphere;

}  // namespace

void screen_space_ambient_occlusion(const FrameBuffer& frame, const Camera& camera, float aspect,
                                    float radius, Image& out) {
    const int width = frame.width(), height = frame.height();
    PixelRays rays;
    rays.eye = camera.eye();
    rays.right = glm::normalize(Vec3(camera.world_from_view[0]));
    rays.up = glm::normalize(Vec3(camera.world_from_view[1]));
    rays.forward = -glm::normalize(Vec3(camera.world_from_view[2]));
    rays.orthographic = camera.projection == Projection::kOrthographic;
    const float tan_y = rays.orthographic
                            ? 0.5f * camera.ortho_height
                            : std::tan(glm::radians(camera.vertical_fov_degrees) * 0.5f);
    rays.half_height = tan_y;
    rays.half_width = tan_y * aspect;
    rays.near = camera.near_clip;
    rays.far = camera.far_clip;
    rays.width = width;
    rays.height = height;
    auto at = [&](int x, int y) { return size_t(y) * size_t(width) + size_t(x); };
    std::vector<float> raw(size_t(width) * size_t(height), 1.0f), depth(raw.size(), 0.0f);
    std::vector<Vec3> normal(raw.size(), Vec3(0.0f));
    tbb::parallel_for(0, height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            const size_t i = at(x, y);
            const float d = rays.depth_of(frame.inverse_w[i]);
            if (d == 0.0f) continue;
            const Vec3 p = rays.point(float(x) + 0.5f, float(y) + 0.5f, d);
            Vec3 n = Vec3(frame.color.pixels[i]);
            if (glm::dot(n, rays.eye - p) < 0.0f && !rays.orthographic) n = -n;
            if (rays.orthographic && glm::dot(n, rays.forward) > 0.0f) n = -n;
            depth[i] = d;
            normal[i] = n;
            const Frame axes = Frame::from_z(n);
            // The pattern's turn of the directions about the normal, and its offset of the steps.
            const int cell = (y % kPattern) * kPattern + (x % kPattern);
            const float turn = 2.0f * kPi * float(cell) / float(kPattern * kPattern);
            const float c = std::cos(turn), s = std::sin(turn);
            const float jitter =
                (float((cell * 7) % (kPattern * kPattern)) + 0.5f) / float(kPattern * kPattern);
            const Vec3 start = p + n * (1e-3f * radius);
            int open = 0;
            for (const Vec3& local : kHemisphere.d) {
                const Vec3 dir = axes.to_world(
                    Vec3(c * local.x - s * local.y, s * local.x + c * local.y, local.z));
                bool occluded = false;
                for (int k = 0; k < kSteps && !occluded; ++k) {
                    const Vec3 q = start + dir * (radius * (float(k) + jitter) / float(kSteps));
                    float qx, qy, qd;
                    if (!rays.project(q, qx, qy, qd)) break;
                    const float seen = rays.depth_of(frame.inverse_w[at(int(qx), int(qy))]);
                    const float bias = 2e-3f * radius + 1e-4f * qd;
                    occluded = seen > 0.0f && seen < qd - bias && qd - seen < radius;
                }
                open += !occluded;
            }
            raw[i] = float(open) / float(kDirections);
        }
    });
    // The pattern's 4 × 4 pixels averaged, over neighbours on the same surface.
    out = Image(width, height);
    out.content = ImageContent::kRadiance;
    tbb::parallel_for(0, height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            const size_t i = at(x, y);
            if (depth[i] == 0.0f) {
                out.pixels[i] = Color(1.0f);
                continue;
            }
            float sum = 0.0f;
            int count = 0;
            for (int dy = -kPattern / 2; dy < kPattern / 2; ++dy)
                for (int dx = -kPattern / 2; dx < kPattern / 2; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                    const size_t j = at(nx, ny);
                    if (std::abs(depth[j] - depth[i]) > 0.05f * depth[i] ||
                        glm::dot(normal[j], normal[i]) < 0.8f)
                        continue;
                    sum += raw[j];
                    ++count;
                }
            out.pixels[i] = Color(sum / float(count));
        }
    });
}

}  // namespace glint
