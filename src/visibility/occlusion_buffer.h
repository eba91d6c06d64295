#pragma once

#include <cstdint>
#include <vector>

#include "scene/camera.h"
#include "visibility/convex.h"

namespace glint {

// One face of an occluder as the renderer draws it: a convex, planar polygon of an opaque
// surface, camera-relative, front-facing or of a two-sided material; `shared[k]` when its edge
// from vertex k to k + 1 is also an edge of another face of the same surface, the two on
// either side of it (so nothing shows through the seam); `magnitude` the largest world
// coordinate of its vertices, for the rounding margins.
struct OccluderFace {
    std::vector<DVec3> vertices;
    std::vector<uint8_t> shared;
    double magnitude = 0.0;
};

// A small software depth buffer of the best occluders, and the hierarchy of its farthest depths
// that boxes are tested against: the occlusion stage of visibility culling.
//
// It is conservative by construction. A surface (faces joined at shared edges: a box's faces,
// walls that abut) marks the texels that lie wholly inside it: a texel whose centre one of its
// faces covers and that none of its outer edges (the edges not shared, and where the near
// plane cut it) crosses, each with the farthest depth any of its faces touching the texel has
// over it. A box is hidden only where every texel its projection touches holds an occluder
// strictly nearer than the box's nearest point. What the renderer then draws at any sample
// inside those texels is the surface, or something nearer. Margins cover what float rounding of
// the renderer's vertices can move an edge or a depth (a few units in the last place of the
// occluder's coordinates, as world_bounds grows boxes) and its snapping to sub-pixels.
//
// Depth is 1/z, z the distance along the view direction: affine in screen space, so a face's
// extremes over a texel are at the texel's corners. 0 means nothing occludes. The buffer covers
// the view and a guard band around it, where supersampling's jittered samples may look.
// Perspective cameras only; everything is camera-relative and in double (convex.h).
class OcclusionBuffer {
  public:
    static constexpr int kWidth = 256;

    // Clears the buffer for a frame seen from `camera` (its eye the origin).
    void begin(const Camera& camera, double aspect);
    // One surface: faces joined at their shared edges.
    void add_surface(const std::vector<const OccluderFace*>& faces);
    // Builds the hierarchy; call once, after the last polygon, before hides().
    void finish();
    // Whether the camera-relative box lies wholly behind the occluders.
    bool hides(const DBox& box) const;

    uint64_t texels_covered() const { return texels_covered_; }
    int width() const { return width_; }
    int height() const { return height_; }
    // The finest level, row by row from the top (for tests and debug views).
    const std::vector<float>& depths() const { return levels_.front(); }

  private:
    // How many times a box not hidden whole is halved to try again (up to 2^kSplits pieces).
    static constexpr int kSplits = 12;
    struct Rect {
        int x0, x1, y0, y1;  // finest texels, inclusive
    };
    bool hides(const DBox& box, int splits) const;
    bool covers(const DBox& box) const;
    bool nearer(int level, int x, int y, const Rect& rect, float threshold) const;

    DVec3 to_view(DVec3 p) const { return view_from_rel_ * p; }
    double screen_x(DVec3 v) const { return scale_x_ * v.x / -v.z + 0.5 * width_; }
    double screen_y(DVec3 v) const { return -scale_y_ * v.y / -v.z + 0.5 * height_; }

    glm::dmat3 view_from_rel_{1.0};
    double near_ = 0.0, scale_x_ = 0.0, scale_y_ = 0.0;
    int width_ = 0, height_ = 0;
    std::vector<std::vector<float>> levels_;  // level 0 the buffer; each next the 2×2 minima
    std::vector<int> level_width_, level_height_;
    uint64_t texels_covered_ = 0;
    // A face on screen (in texels), clipped to the near plane.
    struct ScreenFace {
        struct Edge {
            double a, b, d;  // a·x + b·y + d ≥ 0 inside, (a, b) a unit vector
            double margin;   // how far rounding may move it, in texels
        };
        std::vector<DVec3> screen;
        std::vector<Edge> edges;
        // Per vertex, of its edge to the next: outer (not shared), and its margin.
        std::vector<uint8_t> outer;
        std::vector<double> margin;
        double widest_margin = 0.0;
        double gx = 0.0, gy = 0.0, g0 = 0.0;  // 1/z = gx·x + gy·y + g0
        double rounding = 0.0;                // depth's relative error per unit of 1/z
        double min_y = 0.0, max_y = 0.0;
    };
    bool project(const OccluderFace& face, ScreenFace& out);
    void touch(const ScreenFace& face);
    void block(DVec3 from, DVec3 to, double margin);

    // Per surface, reused: the texels its faces touch, the farthest depth over each, whether a
    // face covers its centre, whether an outer edge crosses it.
    std::vector<float> surface_depth_;
    std::vector<uint8_t> surface_flags_;
    std::vector<uint32_t> touched_;
    std::vector<ScreenFace> projected_;
    std::vector<DVec3> view_, clipped_;
    std::vector<uint8_t> clipped_shared_;
};

}  // namespace glint
