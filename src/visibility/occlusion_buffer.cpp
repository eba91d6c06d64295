#include "visibility/occlusion_buffer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

namespace {

// The view's half-extent grown by this fraction on every side: supersampling jitters samples up
// to half a pixel beyond the view, which is within it for any image 16 pixels wide and high or
// more.
constexpr double kGuardBand = 1.0 / 16.0;
// How far inside an occluder's edges a texel must lie, in texels, beyond the rounding of its
// vertices: the renderer's snapping to 1/256 pixel is 0.1 texel for an image 26 pixels wide.
constexpr double kEdgeMargin = 0.125;
// Relative depth margins: an occluder's farthest depth is taken nearer still, and a box
// counts as nearer than it is; float depth in the buffer then rounds within them.
constexpr double kDepthMargin = 1e-6;

}  // namespace

void OcclusionBuffer::begin(const Camera& camera, double aspect) {
    view_from_rel_ = glm::inverse(glm::dmat3(glm::dmat4(camera.world_from_view)));
    near_ = camera.near_clip;
    const double t = std::tan(0.5 * glm::radians(double(camera.vertical_fov_degrees)));
    width_ = kWidth;
    height_ = int(std::clamp(std::lround(double(kWidth) / aspect), 8l, 1024l));
    scale_x_ = 0.5 * width_ / ((1.0 + kGuardBand) * t * aspect);
    scale_y_ = 0.5 * height_ / ((1.0 + kGuardBand) * t);
    // The levels keep their storage from frame to frame (a frame allocates nothing).
    level_width_.assign(1, width_);
    level_height_.assign(1, height_);
    while (level_width_.back() > 1 || level_height_.back() > 1) {
        level_width_.push_back((level_width_.back() + 1) / 2);
        level_height_.push_back((level_height_.back() + 1) / 2);
    }
    levels_.resize(level_width_.size());
    for (size_t l = 0; l < levels_.size(); ++l)
        levels_[l].resize(size_t(level_width_[l]) * size_t(level_height_[l]));
    std::fill(levels_[0].begin(), levels_[0].end(), 0.0f);
    surface_depth_.resize(levels_[0].size());
    surface_flags_.resize(levels_[0].size(), 0);  // add_surface leaves them clear
    touched_.clear();
    texels_covered_ = 0;
}

bool OcclusionBuffer::project(const OccluderFace& face, ScreenFace& out) {
    view_.clear();
    for (DVec3 p : face.vertices) view_.push_back(to_view(p));
    // What the renderer clips away at its near plane hides nothing: keep what lies beyond it,
    // with the near plane itself a hair further out. The edge the cut makes is an outer one.
    const double clip = near_ * (1.0 + 1e-6) + std::ldexp(face.magnitude, -20);
    clipped_.clear();
    clipped_shared_.clear();
    const size_t count = view_.size();
    for (size_t k = 0; k < count; ++k) {
        const DVec3 a = view_[k], b = view_[(k + 1) % count];
        const double da = -a.z - clip, db = -b.z - clip;
        const uint8_t shared = k < face.shared.size() ? face.shared[k] : 0;
        if (da >= 0.0) {
            clipped_.push_back(a);
            clipped_shared_.push_back(shared);
        }
        if ((da >= 0.0) != (db >= 0.0)) {
            clipped_.push_back(a + (b - a) * (da / (da - db)));
            clipped_shared_.push_back(db >= 0.0 ? shared : 0);
        }
    }
    const size_t n = clipped_.size();
    if (n < 3) return false;
    const DVec3 normal = newell_vector(clipped_);
    const double c = glm::dot(normal, clipped_[0]);  // the plane: normal · v = c
    // Edge-on: the culler keeps no face within far more than this of it.
    if (!(std::fabs(c) > 1e-9 * glm::length(normal) * glm::length(clipped_[0]))) return false;
    // How far rounding may move the renderer's vertices, in scene units: a few units in the last
    // place of their world and camera-relative coordinates. On screen that is most at an
    // edge's nearer end; in depth it is a relative error of `rounding` × 1/z.
    double farthest_vertex = 0.0;
    for (DVec3 v : clipped_) farthest_vertex = std::max(farthest_vertex, -v.z);
    const double rounding = std::ldexp(face.magnitude + farthest_vertex, -20);
    out.rounding = 4.0 * rounding;
    // 1/z over the screen, from the plane: the view ray through (x, y) is z·(dx, dy, −1).
    out.gx = normal.x / (scale_x_ * c);
    out.gy = -normal.y / (scale_y_ * c);
    out.g0 =
        (-normal.x * 0.5 * width_ / scale_x_ + normal.y * 0.5 * height_ / scale_y_ - normal.z) / c;

    out.screen.resize(n);
    out.outer.resize(n);
    out.margin.resize(n);
    const double per_unit = std::max(scale_x_, scale_y_);
    double cx = 0.0, cy = 0.0;
    out.min_y = INFINITY;
    out.max_y = -INFINITY;
    for (size_t k = 0; k < n; ++k) {
        out.screen[k] = DVec3(screen_x(clipped_[k]), screen_y(clipped_[k]), 0.0);
        out.outer[k] = clipped_shared_[k] ? 0 : 1;
        const double nearer_end = std::min(-clipped_[k].z, -clipped_[(k + 1) % n].z);
        out.margin[k] = kEdgeMargin + rounding / nearer_end * per_unit;

        cx += out.screen[k].x / double(n);
        cy += out.screen[k].y / double(n);
        out.min_y = std::min(out.min_y, out.screen[k].y);
        out.max_y = std::max(out.max_y, out.screen[k].y);
    }
    out.edges.clear();
    out.widest_margin = 0.0;
    for (size_t k = 0; k < n; ++k) out.widest_margin = std::max(out.widest_margin, out.margin[k]);
    for (size_t k = 0; k < n; ++k) {
        const DVec3 p = out.screen[k], q = out.screen[(k + 1) % n];
        double a = -(q.y - p.y), b = q.x - p.x;
        const double length = std::hypot(a, b);
        if (!(length > 0.0)) continue;
        a /= length;
        b /= length;
        double d = -(a * p.x + b * p.y);
        if (a * cx + b * cy + d < 0.0) a = -a, b = -b, d = -d;
        out.edges.push_back({a, b, d, out.margin[k]});
    }
    return out.edges.size() >= 3;
}

namespace {

constexpr uint8_t kTouched = 1, kCentreCovered = 2, kOuterEdge = 4;

// The texel a coordinate falls in, clamped to the buffer (in double first: a vertex near the
// near plane can project a long way off it).
int texel_at_least(double v) { return int(std::clamp(std::floor(v), 0.0, 1073741824.0)); }
int texel_at_most(double v, int size) {
    return int(std::clamp(std::floor(v), -1.0, double(size - 1)));
}

// On a row of texels centred at yc, the first and last texel (lo > hi: none) at whose centre
// every edge's line is at least `reach` inside — with `touching`, the texels some corner of
// which is within the edge's margin of its inside instead.
template <class Edge>
std::pair<double, double> row_span(const std::vector<Edge>& edges, double yc, double reach,
                                   bool touching, double last) {
    double lo = 0.0, hi = last;
    for (size_t e = 0; e < edges.size() && lo <= hi; ++e) {
        const Edge& g = edges[e];
        const double within =
            touching ? -g.margin - 0.5 * (std::fabs(g.a) + std::fabs(g.b)) : reach;
        const double rest = within - g.b * yc - g.d;  // a·xc ≥ rest
        if (g.a > 0.0) {
            lo = std::max(lo, std::ceil(rest / g.a - 0.5));
        } else if (g.a < 0.0) {
            hi = std::min(hi, std::floor(rest / g.a - 0.5));
        } else if (rest > 0.0) {
            hi = -1.0;
        }
    }
    return {lo, hi};
}

}  // namespace

void OcclusionBuffer::touch(const ScreenFace& face) {
    const int y0 = texel_at_least(face.min_y - face.widest_margin),
              y1 = texel_at_most(face.max_y + face.widest_margin, height_);
    const double slack = 0.5 * (std::fabs(face.gx) + std::fabs(face.gy));
    for (int y = y0; y <= y1; ++y) {
        const double yc = y + 0.5;
        // Touched: some corner within the margin of the inside of every edge.
        const auto [lo, hi] = row_span(face.edges, yc, 0.0, true, width_ - 1);
        // The centre inside (a shared edge's centres belong to both faces).
        const auto [clo, chi] = row_span(face.edges, yc, -1e-9, false, width_ - 1);
        if (lo > hi) continue;  // (then both lie in the row)
        for (int x = int(lo); x <= int(hi); ++x) {
            const size_t t = size_t(y) * size_t(width_) + size_t(x);
            if (!(surface_flags_[t] & kTouched)) {
                surface_flags_[t] = kTouched;
                surface_depth_[t] = INFINITY;
                touched_.push_back(uint32_t(t));
            }
            const double least = face.gx * (x + 0.5) + face.gy * yc + face.g0 - slack;
            const double farthest = least * (1.0 - face.rounding * least - kDepthMargin);
            surface_depth_[t] = float(std::min(double(surface_depth_[t]), farthest));
            if (x >= clo && x <= chi) surface_flags_[t] |= kCentreCovered;
        }
    }
}

// Marks the touched texels that the segment passes within `margin` of.
void OcclusionBuffer::block(DVec3 p, DVec3 q, double margin) {
    const int y0 = texel_at_least(std::min(p.y, q.y) - margin),
              y1 = texel_at_most(std::max(p.y, q.y) + margin, height_);
    for (int y = y0; y <= y1; ++y) {
        // The part of the segment within the row's band, grown by the margin.
        double t0 = 0.0, t1 = 1.0;
        const double dy = q.y - p.y, lo = y - margin, hi = y + 1 + margin;
        if (dy != 0.0) {
            double a = (lo - p.y) / dy, b = (hi - p.y) / dy;
            if (a > b) std::swap(a, b);
            t0 = std::max(t0, a);
            t1 = std::min(t1, b);
            if (t0 > t1) continue;
        } else if (p.y < lo || p.y > hi) {
            continue;
        }
        const double xa = p.x + (q.x - p.x) * t0, xb = p.x + (q.x - p.x) * t1;
        const int x0 = texel_at_least(std::min(xa, xb) - margin),
                  x1 = texel_at_most(std::max(xa, xb) + margin, width_);
        for (int x = x0; x <= x1; ++x) {
            const size_t t = size_t(y) * size_t(width_) + size_t(x);
            if (surface_flags_[t] & kTouched) surface_flags_[t] |= kOuterEdge;
        }
    }
}

void OcclusionBuffer::add_surface(const std::vector<const OccluderFace*>& faces) {
    projected_.resize(std::max(projected_.size(), faces.size()));
    size_t kept = 0;
    for (const OccluderFace* face : faces)
        if (project(*face, projected_[kept])) touch(projected_[kept++]);
    for (size_t f = 0; f < kept; ++f) {
        const ScreenFace& face = projected_[f];
        const size_t n = face.screen.size();
        for (size_t k = 0; k < n; ++k)
            if (face.outer[k]) block(face.screen[k], face.screen[(k + 1) % n], face.margin[k]);
    }
    std::vector<float>& buffer = levels_[0];
    for (uint32_t t : touched_) {
        const float depth = surface_depth_[t];
        if (surface_flags_[t] == (kTouched | kCentreCovered) && depth > 0.0f && depth < INFINITY &&
            depth > buffer[t]) {
            buffer[t] = depth;
            ++texels_covered_;
        }
        surface_flags_[t] = 0;
    }
    touched_.clear();
}

void OcclusionBuffer::finish() {
    for (size_t l = 1; l < levels_.size(); ++l) {
        const int w = level_width_[l - 1], h = level_height_[l - 1];
        const int nw = level_width_[l], nh = level_height_[l];
        const std::vector<float>& fine = levels_[l - 1];
        std::vector<float>& coarse = levels_[l];
        for (int y = 0; y < nh; ++y)
            for (int x = 0; x < nw; ++x) {
                float least = INFINITY;
                for (int fy = 2 * y; fy < std::min(h, 2 * y + 2); ++fy)
                    for (int fx = 2 * x; fx < std::min(w, 2 * x + 2); ++fx)
                        least = std::min(least, fine[size_t(fy) * size_t(w) + size_t(fx)]);
                coarse[size_t(y) * size_t(nw) + size_t(x)] = least;
            }
    }
}

bool OcclusionBuffer::hides(const DBox& box) const { return hides(box, kSplits); }

// One depth for the whole box is weak for a long box seen at a slant (a floor under a roof, a
// wall's end inside the wall it meets): its nearest point is nearer than the occluder over its
// far end, and its screen rectangle larger than its outline. Where the box is not hidden whole,
// its halves (split across the longest side) may each be. A box that shows ends it at the first
// piece that does.
bool OcclusionBuffer::hides(const DBox& box, int splits) const {
    if (covers(box)) return true;
    if (splits == 0) return false;
    const DVec3 extent = box.max - box.min;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                     : extent.y >= extent.z                       ? 1
                                                                  : 2;
    DBox low = box, high = box;
    low.max[axis] = high.min[axis] = 0.5 * (box.min[axis] + box.max[axis]);
    return hides(low, splits - 1) && hides(high, splits - 1);
}

bool OcclusionBuffer::covers(const DBox& box) const {
    double nearest = INFINITY, min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY,
           max_y = -INFINITY;
    for (int i = 0; i < 8; ++i) {
        const DVec3 v = to_view(DVec3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                                      i & 4 ? box.max.z : box.min.z));
        // Depth is linear: the box's nearest point is a corner. One at or before the near
        // plane may be in front of everything drawn.
        if (!(-v.z > near_)) return false;
        nearest = std::min(nearest, -v.z);
        const double x = screen_x(v), y = screen_y(v);
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
    }
    // No sample looks beyond the guard band: only the part of the box within it counts.
    const Rect rect{texel_at_least(min_x), texel_at_most(max_x, width_), texel_at_least(min_y),
                    texel_at_most(max_y, height_)};
    if (rect.x0 > rect.x1 || rect.y0 > rect.y1) return false;  // wholly beyond: not judged here
    int level = 0;
    while ((rect.x1 >> level) - (rect.x0 >> level) > 1 ||
           (rect.y1 >> level) - (rect.y0 >> level) > 1)
        ++level;
    const float threshold = float((1.0 + kDepthMargin) / nearest);
    for (int y = rect.y0 >> level; y <= rect.y1 >> level; ++y)
        for (int x = rect.x0 >> level; x <= rect.x1 >> level; ++x)
            if (!nearer(level, x, y, rect, threshold)) return false;
    return true;
}

// Whether every finest texel of `rect` under texel (x, y) of `level` holds a depth above
// `threshold`: the coarse texel's least where it answers, its children's where it does not.
bool OcclusionBuffer::nearer(int level, int x, int y, const Rect& rect, float threshold) const {
    const float depth =
        levels_[size_t(level)][size_t(y) * size_t(level_width_[size_t(level)]) + size_t(x)];
    if (depth > threshold) return true;
    if (level == 0) return false;
    const int child = level - 1;
    for (int cy = 2 * y; cy <= 2 * y + 1; ++cy)
        for (int cx = 2 * x; cx <= 2 * x + 1; ++cx) {
            const bool in_rect = cx >= rect.x0 >> child && cx <= rect.x1 >> child &&
                                 cy >= rect.y0 >> child && cy <= rect.y1 >> child;
            if (in_rect && !nearer(child, cx, cy, rect, threshold)) return false;
        }
    return true;
}

}  // namespace glint
