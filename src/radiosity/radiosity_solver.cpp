#include "radiosity/radiosity_solver.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <unordered_map>

#include "core/offset.h"
#include "shading/light_sample.h"
#include "shading/sampling.h"

namespace glint {

namespace {

// Form-factor rows are kept up to this many entries (512 MiB); beyond, rows are recomputed.
constexpr size_t kRowCacheEntries = size_t(1) << 26;

bool visible(const Accelerator& visibility, Vec3 from, Vec3 from_normal, Vec3 to, Vec3 to_normal) {
    return !visibility.occluded(shadow_ray_between(from, from_normal, to, to_normal));
}

// A shooter's sample points: the centroids of its midpoint subdivision, 1, 4 and 16 of them,
// each standing for an equal share of its area.
struct ShooterPoints {
    std::vector<Vec3> level[3];
};

void subdivide_centroids(Vec3 a, Vec3 b, Vec3 c, int depth, std::vector<Vec3>& out) {
    if (depth == 0) {
        out.push_back((a + b + c) / 3.0f);
        return;
    }
    Vec3 ab = 0.5f * (a + b), bc = 0.5f * (b + c), ca = 0.5f * (c + a);
    subdivide_centroids(a, ab, ca, depth - 1, out);
    subdivide_centroids(ab, b, bc, depth - 1, out);
    subdivide_centroids(ca, bc, c, depth - 1, out);
    subdivide_centroids(ab, bc, ca, depth - 1, out);
}

ShooterPoints shooter_points(const Patch& p) {
    ShooterPoints s;
    for (int d = 0; d < 3; ++d)
        subdivide_centroids(p.corners[0], p.corners[1], p.corners[2], d, s.level[d]);
    return s;
}

// The non-zero form factors of one shooter: receiver j gets `factor` of its radiance.
struct FormFactorRow {
    std::vector<uint32_t> receiver;
    std::vector<float> factor;
};

class FormFactors {
  public:
    FormFactors(const PatchMesh& mesh, const Accelerator& visibility)
        : mesh_(mesh),
          visibility_(visibility),
          rows_(mesh.patches.size()),
          dense_(mesh.patches.size()) {}

    // F from every patch j to patch i (the share of i's radiance that reaches j's centroid).
    const FormFactorRow& row(size_t i) {
        FormFactorRow& kept = rows_[i];
        if (!kept.receiver.empty()) return kept;
        compute(i, dense_);
        FormFactorRow& row = cached_ < kRowCacheEntries ? kept : scratch_;
        row.receiver.clear();
        row.factor.clear();
        for (uint32_t j = 0; j < dense_.size(); ++j)
            if (dense_[j] > 0.0f) {
                row.receiver.push_back(j);
                row.factor.push_back(dense_[j]);
            }
        if (&row == &kept) cached_ += row.receiver.size();
        return row;
    }

  private:
    void compute(size_t i, std::vector<float>& row) const {
        const std::vector<Patch>& patches = mesh_.patches;
        const Patch& shooter = patches[i];
        const ShooterPoints points = shooter_points(shooter);
        tbb::parallel_for(size_t(0), patches.size(), [&](size_t j) {
            const Patch& r = patches[j];
            row[j] = 0.0f;
            if (j == i || !faces(shooter, r.centroid) ||
                !(faces(r, shooter.corners[0]) || faces(r, shooter.corners[1]) ||
                  faces(r, shooter.corners[2])))
                return;
            Vec3 to_shooter = shooter.centroid - r.centroid;
            float d2 = glm::dot(to_shooter, to_shooter);
            int level = d2 > 16.0f * shooter.area ? 0 : d2 > 2.0f * shooter.area ? 1 : 2;
            const std::vector<Vec3>& ys = points.level[level];
            const float share = shooter.area / float(ys.size());
            float sum = 0.0f;
            for (Vec3 y : ys) {
                Vec3 w = y - r.centroid;
                float r2 = glm::dot(w, w);
                if (!(r2 > 0.0f)) continue;
                float inv = 1.0f / std::sqrt(r2);
                float cos_r = glm::dot(w, r.normal) * inv,
                      cos_s = -glm::dot(w, shooter.normal) * inv;
                if (cos_r <= 0.0f || cos_s <= 0.0f) continue;
                if (!visible(visibility_, r.centroid, r.normal, y, shooter.normal)) continue;
                sum += cos_r * cos_s * share / (kPi * r2 + share);
            }
            row[j] = sum;
        });
    }

    // Whether p lies on the side patch `of` faces (no point behind it can exchange light).
    static bool faces(const Patch& of, Vec3 p) {
        return glm::dot(p - of.centroid, of.normal) > 0.0f;
    }

    const PatchMesh& mesh_;
    const Accelerator& visibility_;
    std::vector<FormFactorRow> rows_;
    std::vector<float> dense_;  // the row being computed, one entry per patch
    FormFactorRow scratch_;     // a row that did not fit in the cache
    size_t cached_ = 0;         // entries in rows_
};

glm::dvec3 dvec(Color c) { return glm::dvec3(c); }

// Each corner's radiance: the area-weighted mean of the patches that share the corner's
// position, material and side (normals within 45°), so Gouraud shading hides the patch grid
// without blending a wall into the floor or a lamp into the ceiling around it.
std::vector<std::array<Color, 3>> smooth_to_corners(const PatchMesh& mesh,
                                                    const std::vector<Color>& radiance) {
    struct Key {
        float x, y, z;
        bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
    };
    struct KeyHash {
        size_t operator()(const Key& k) const {
            auto bits = [](float f) {
                uint32_t u;
                std::memcpy(&u, &f, 4);
                return size_t(u);
            };
            return bits(k.x) * 73856093u ^ bits(k.y) * 19349663u ^ bits(k.z) * 83492791u;
        }
    };
    std::unordered_map<Key, std::vector<uint32_t>, KeyHash> at_position;
    const std::vector<Patch>& patches = mesh.patches;
    for (uint32_t p = 0; p < patches.size(); ++p)
        for (Vec3 c : patches[p].corners) at_position[Key{c.x, c.y, c.z}].push_back(p);
    std::vector<std::array<Color, 3>> corners(patches.size());
    tbb::parallel_for(size_t(0), patches.size(), [&](size_t p) {
        const Patch& patch = patches[p];
        for (int k = 0; k < 3; ++k) {
            Vec3 c = patch.corners[k];
            Color sum(0.0f);
            float weight = 0.0f;
            for (uint32_t q : at_position.at(Key{c.x, c.y, c.z})) {
                const Patch& other = patches[q];
                if (other.material != patch.material || other.back != patch.back ||
                    glm::dot(other.normal, patch.normal) < 0.7071f)
                    continue;
                sum += other.area * radiance[q];
                weight += other.area;
            }
            corners[p][size_t(k)] = weight > 0.0f ? sum / weight : radiance[p];
        }
    });
    return corners;
}

// Punctual lights, received at each patch's centroid (their light has no area to shoot from):
// adds to the radiances, the unshot radiances and the absorbed power.
void receive_punctual_lights(const std::vector<Patch>& patches, const Scene& scene,
                             const Accelerator& visibility, RadiositySolution& out,
                             std::vector<Color>& unshot) {
    const size_t n = patches.size();
    for (const Light& light : scene.lights) {
        std::vector<Color> received(n);
        tbb::parallel_for(size_t(0), n, [&](size_t j) {
            const Patch& r = patches[j];
            LightSample s = sample_light(light, r.centroid);
            float cosine = glm::dot(s.to_light, r.normal);
            if (cosine <= 0.0f || max_component(s.intensity) <= 0.0f) return;
            Vec3 far = std::isfinite(s.distance) ? r.centroid + s.distance * s.to_light
                                                 : r.centroid + 1e6f * s.to_light;
            Vec3 from = offset_ray_origin(r.centroid, r.normal, s.to_light);
            Ray ray{from, far - from, 0.0f, std::isfinite(s.distance) ? 1.0f : kInfinity};
            if (visibility.occluded(ray)) return;
            received[j] = s.intensity * cosine;  // irradiance / π
        });
        for (size_t j = 0; j < n; ++j) {
            Color add = patches[j].reflectance * received[j];
            out.radiance[j] += add;
            unshot[j] += add;
            out.absorbed += kPi * double(patches[j].area) *
                            dvec((Color(1.0f) - patches[j].reflectance) * received[j]);
        }
    }
}

}  // namespace

Scene patch_scene(const PatchMesh& mesh) {
    Scene scene;
    TriangleMesh triangles;
    triangles.positions = mesh.triangles;
    triangles.indices.resize(mesh.triangles.size());
    for (uint32_t i = 0; i < triangles.indices.size(); ++i) triangles.indices[i] = i;
    scene.meshes.push_back(std::move(triangles));
    scene.instances.push_back(Instance{});
    return scene;
}

RadiositySolution solve_radiosity(const PatchMesh& mesh, const Scene& scene,
                                  const Accelerator& visibility, const RadiositySettings& settings,
                                  Progress* progress, const std::function<bool()>& stop_requested) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Patch>& patches = mesh.patches;
    const size_t n = patches.size();
    RadiositySolution out;
    out.radiance.resize(n);
    std::vector<Color> unshot(n);
    for (size_t i = 0; i < n; ++i) {
        out.radiance[i] = unshot[i] = patches[i].emission;
        out.emitted += kPi * double(patches[i].area) * dvec(patches[i].emission);
    }
    receive_punctual_lights(patches, scene, visibility, out, unshot);

    // Unshot power per patch (luminance, W), updated as patches receive; the sum is recomputed
    // every kResum shots so thousands of small updates cannot drift.
    constexpr int kResum = 256;
    std::vector<double> power(n);
    auto update_power = [&](size_t i) {
        power[i] = kPi * double(patches[i].area) * double(luminance(unshot[i]));
    };
    double unshot_power = 0.0;
    for (size_t i = 0; i < n; ++i) {
        update_power(i);
        unshot_power += power[i];
    }
    const double emitted = luminance(Color(out.emitted));
    const double initial = unshot_power;
    FormFactors factors(mesh, visibility);
    auto residual = [&] { return emitted > 0.0 ? unshot_power / emitted : 0.0; };
    while (out.shots < settings.max_shots && unshot_power > 0.0 &&
           residual() >= settings.threshold) {
        const size_t i = size_t(std::max_element(power.begin(), power.end()) - power.begin());
        const FormFactorRow& row = factors.row(i);
        const Color shot = unshot[i];
        unshot[i] = Color(0.0f);
        unshot_power -= power[i];
        power[i] = 0.0;
        glm::dvec3 received(0.0);
        for (size_t k = 0; k < row.receiver.size(); ++k) {
            const size_t j = row.receiver[k];
            Color arriving = shot * row.factor[k];  // irradiance / π at j
            Color add = patches[j].reflectance * arriving;
            out.radiance[j] += add;
            unshot[j] += add;
            unshot_power -= power[j];
            update_power(j);
            unshot_power += power[j];
            glm::dvec3 watts = kPi * double(patches[j].area) * dvec(arriving);
            received += watts;
            out.absorbed += watts * (1.0 - dvec(patches[j].reflectance));
        }
        out.escaped += kPi * double(patches[i].area) * dvec(shot) - received;
        if (++out.shots % kResum == 0) {
            unshot_power = 0.0;
            for (double p : power) unshot_power += p;
            if (progress && initial > 0.0)
                progress->update(
                    int64_t(1000.0 *
                            std::min(1.0, std::log(initial / std::max(unshot_power, 1e-300)) /
                                              std::log(1.0 / settings.threshold))),
                    1000);
        }
        // Asked after every shot: on a fine mesh one shot may take a second.
        if (stop_requested && stop_requested()) {
            out.stopped = true;
            break;
        }
    }
    for (size_t i = 0; i < n; ++i) out.unshot += kPi * double(patches[i].area) * dvec(unshot[i]);
    out.residual = residual();
    out.converged = out.residual < settings.threshold || unshot_power == 0.0;
    out.corner_radiance = smooth_to_corners(mesh, out.radiance);
    if (progress) progress->finish();
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace glint
