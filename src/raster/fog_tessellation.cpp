#include "raster/fog_tessellation.h"

#include <cmath>

#include "raster/vertex_fog.h"

namespace glint {
namespace {

class FogRefiner {
  public:
    FogRefiner(const FogSettings& fog, const FogView& view, float tolerance, TriangleBatch& out)
        : fog_(fog), view_(view), tolerance_(tolerance), out_(out) {}

    void triangle(const SurfaceVertex& a, const SurfaceVertex& b, const SurfaceVertex& c) {
        const bool split[3] = {splits(a, b), splits(b, c), splits(c, a)};
        const int count = int(split[0]) + int(split[1]) + int(split[2]);
        if (count == 0) return emit(a, b, c);
        if (count == 3) {
            const SurfaceVertex ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            triangle(a, ab, ca);
            triangle(ab, b, bc);
            triangle(ca, bc, c);
            triangle(ab, bc, ca);
            return;
        }
        // Turned so that the split edges come first: (v0, v1), then (v1, v2). The order of
        // the corners, and so the winding, is kept.
        const SurfaceVertex* v[3] = {&a, &b, &c};
        int first = 0;
        if (count == 1)
            first = split[0] ? 0 : split[1] ? 1 : 2;
        else
            first = !split[2] ? 0 : !split[0] ? 1 : 2;
        const SurfaceVertex &v0 = *v[first], &v1 = *v[(first + 1) % 3], &v2 = *v[(first + 2) % 3];
        const SurfaceVertex m01 = midpoint(v0, v1);
        if (count == 1) {
            triangle(v0, m01, v2);
            triangle(m01, v1, v2);
            return;
        }
        const SurfaceVertex m12 = midpoint(v1, v2);
        triangle(m01, v1, m12);
        triangle(v0, m01, m12);
        triangle(v0, m12, v2);
    }

  private:
    static SurfaceVertex midpoint(const SurfaceVertex& a, const SurfaceVertex& b) {
        return blend_vertices(0.5f * (a.position + b.position), a, b, b, Vec3(0.5f, 0.5f, 0.0f));
    }

    // Symmetric in a and b, bit for bit, so both triangles on an edge decide alike.
    bool splits(const SurfaceVertex& a, const SurfaceVertex& b) const {
        const Vec3 pa = a.position, pb = b.position;
        const float length = glm::length(pb - pa);
        const float reach = glm::length(pa - view_.eye) + glm::length(pb - view_.eye);
        const float magnitude = std::max(max_component(glm::abs(pa)), max_component(glm::abs(pb)));
        if (!(length > 1e-4f * 0.5f * reach && length > 1e-5f * std::max(magnitude, 1.0f)))
            return false;
        const Vec3 m = 0.5f * (pa + pb);
        const float exact = fog_factor(fog_, fog_distance(fog_, view_, m));
        float carried = carried_fog(fog_, view_, pa) + carried_fog(fog_, view_, pb);
        if (fog_.distance == FogDistance::kDeviceDepth) {
            const float w =
                fog_clip_w(view_, pa.x, pa.y, pa.z) + fog_clip_w(view_, pb.x, pb.y, pb.z);
            if (!(w > 0.0f)) return false;  // behind the eye: clipped away
            carried /= w;
        } else {
            carried *= 0.5f;
        }
        const float interpolated = fog_.evaluation == FogEvaluation::kVertex
                                       ? glm::clamp(carried, 0.0f, 1.0f)
                                       : fog_factor(fog_, carried);
        return std::fabs(interpolated - exact) > tolerance_;
    }

    void emit(const SurfaceVertex& a, const SurfaceVertex& b, const SurfaceVertex& c) {
        for (const SurfaceVertex* v : {&a, &b, &c}) {
            out_.indices.push_back(uint32_t(out_.vertices.size()));
            out_.vertices.push_back(*v);
        }
    }

    const FogSettings& fog_;
    const FogView& view_;
    float tolerance_;
    TriangleBatch& out_;
};

}  // namespace

TriangleBatch refine_for_vertex_fog(const TriangleBatch& batch, const FogSettings& fog,
                                    const FogView& view, float tolerance) {
    TriangleBatch out;
    out.material = batch.material;
    FogRefiner refiner(fog, view, tolerance, out);
    for (size_t t = 0; t + 2 < batch.indices.size(); t += 3)
        refiner.triangle(batch.vertices[batch.indices[t]], batch.vertices[batch.indices[t + 1]],
                         batch.vertices[batch.indices[t + 2]]);
    return out;
}

}  // namespace glint
