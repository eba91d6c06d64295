#include "visibility/level_generator.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/math.h"
#include "core/rng.h"

namespace glint {

namespace {

using Json = nlohmann::ordered_json;

constexpr float kRoomWidth = 6.0f, kRoomHeight = 3.0f, kWall = 0.2f;
constexpr float kDoorWidth = 1.2f, kDoorHeight = 2.2f, kStairwell = 2.0f, kEye = 1.7f;
// How far the outdoor zone reaches into the building's outer shell, and around the level.
constexpr float kInto = 0.01f, kFar = 1000.0f;

Json vec(float x, float y, float z) { return Json::array({x, y, z}); }

struct Room {
    int floor, row, column;
    float x0, z0, y0;  // the corner with the smallest coordinates
    std::string zone;
};

// A rectangle of grid cells, [i0, i1) × [j0, j1).
struct CellRectangle {
    int i0, i1, j0, j1;
};

// The cells of an ni × nj grid where `filled`, as rectangles: the runs along j of each row i,
// each joined with the same run of the rows after it.
template <class Filled>
std::vector<CellRectangle> cell_rectangles(int ni, int nj, Filled filled) {
    std::vector<CellRectangle> done, open;
    for (int i = 0; i <= ni; ++i) {
        std::vector<CellRectangle> runs;
        for (int j = 0; i < ni && j < nj;) {
            if (!filled(i, j)) {
                ++j;
                continue;
            }
            int end = j;
            while (end < nj && filled(i, end)) ++end;
            runs.push_back({i, i + 1, j, end});
            j = end;
        }
        std::vector<CellRectangle> still_open;
        for (const CellRectangle& o : open) {
            auto same = std::find_if(runs.begin(), runs.end(), [&](const CellRectangle& r) {
                return r.j0 == o.j0 && r.j1 == o.j1;
            });
            if (same == runs.end()) {
                done.push_back(o);
            } else {
                still_open.push_back({o.i0, i + 1, o.j0, o.j1});
                runs.erase(same);
            }
        }
        still_open.insert(still_open.end(), runs.begin(), runs.end());
        open = std::move(still_open);
    }
    return done;
}

class LevelWriter {
  public:
    LevelWriter(int rooms, uint64_t seed) : rng_(seed, 0x1e7e1) {
        floors_ = std::clamp(rooms / 12, 1, 8);
        per_floor_ = (rooms + floors_ - 1) / floors_;
        columns_ = int(std::ceil(std::sqrt(double(per_floor_))));
        rows_ = (per_floor_ + columns_ - 1) / columns_;
        for (int f = 0; f < floors_; ++f)
            for (int i = 0; i < per_floor_ && int(rooms_.size()) < rooms; ++i) {
                int r = i / columns_, c = i % columns_;
                rooms_.push_back({f, r, c, float(c) * kRoomWidth, float(r) * kRoomWidth,
                                  float(f) * kRoomHeight,
                                  "room " + std::to_string(f) + "." + std::to_string(i)});
            }
        tree_.assign(rooms_.size(), {});
    }

    Json write() {
        level_["render"] = {{"width", 640},
                            {"height", 360},
                            {"integrator", "raster"},
                            {"shading", "phong"},
                            {"background", vec(0.55f, 0.6f, 0.7f)}};
        level_["camera"] = {{"eye", vec(1, kEye, -20)}, {"look_at", vec(3, kEye, 0)}, {"fov", 60}};
        level_["ambient"] = vec(0.25f, 0.25f, 0.25f);
        level_["fog"] = {
            {"mode", "linear"}, {"start", 30}, {"end", 160}, {"color", vec(0.55f, 0.6f, 0.7f)}};
        level_["materials"] = {{"wall", {{"base_color", vec(0.8f, 0.78f, 0.72f)}}},
                               {"floor", {{"base_color", vec(0.45f, 0.35f, 0.25f)}}},
                               {"door", {{"base_color", vec(0.5f, 0.3f, 0.15f)}}},
                               {"table", {{"base_color", vec(0.35f, 0.2f, 0.1f)}}},
                               {"ball",
                                {{"base_color", vec(0.2f, 0.4f, 0.8f)},
                                 {"specular", vec(0.5f, 0.5f, 0.5f)},
                                 {"shininess", 40}}},
                               {"building", {{"base_color", vec(0.6f, 0.6f, 0.65f)}}},
                               {"tree", {{"base_color", vec(0.2f, 0.5f, 0.2f)}}},
                               {"ground", {{"base_color", vec(0.35f, 0.45f, 0.3f)}}}};
        level_["lights"] = Json::array({{{"type", "directional"},
                                         {"direction", vec(-0.3f, -1.0f, 0.4f)},
                                         {"intensity", 0.8}}});
        objects_ = Json::array();
        zones_ = Json::array();
        portals_ = Json::array();
        anti_portals_ = Json::array();
        for (const Room& room : rooms_) {
            float x1 = room.x0 + kRoomWidth, z1 = room.z0 + kRoomWidth, y1 = room.y0 + kRoomHeight;
            zones_.push_back({{"name", room.zone},
                              {"boxes", Json::array({{{"min", vec(room.x0, room.y0, room.z0)},
                                                      {"max", vec(x1, y1, z1)}}})}});
        }
        add_outdoors();
        add_doors();
        add_floors();
        add_shell_occluders();
        for (const Room& room : rooms_) furnish(room);
        add_camera_path();
        level_["objects"] = objects_;
        level_["zones"] = zones_;
        level_["portals"] = portals_;
        level_["anti_portals"] = anti_portals_;
        level_["camera_path"] = path_;
        return level_;
    }

  private:
    int index(int floor, int row, int column) const {
        if (row < 0 || column < 0 || row >= rows_ || column >= columns_) return -1;
        int i = floor * per_floor_ + row * columns_ + column;
        if (i >= int(rooms_.size()) || row * columns_ + column >= per_floor_) return -1;
        return i;
    }

    void box(const char* material, Vec3 lo, Vec3 hi, const std::string& name) {
        objects_.push_back({{"type", "box"},
                            {"name", name},
                            {"material", material},
                            {"min", vec(lo.x, lo.y, lo.z)},
                            {"max", vec(hi.x, hi.y, hi.z)}});
    }

    static Json polygon(const std::vector<Vec3>& v) {
        Json out = Json::array();
        for (Vec3 p : v) out.push_back(vec(p.x, p.y, p.z));
        return out;
    }

    // A horizontal rectangle at height y over [x0, x1] × [z0, z1].
    static std::vector<Vec3> horizontal_rectangle(float y, float x0, float x1, float z0, float z1) {
        return {Vec3(x0, y, z0), Vec3(x1, y, z0), Vec3(x1, y, z1), Vec3(x0, y, z1)};
    }

    void anti_portal(const std::string& name, const std::vector<Vec3>& v,
                     const std::vector<std::vector<Vec3>>& holes, const std::string& zone = "") {
        Json a = {{"name", name}, {"vertices", polygon(v)}};
        if (!holes.empty()) {
            Json h = Json::array();
            for (const auto& hole : holes) h.push_back(polygon(hole));
            a["holes"] = h;
        }
        if (!zone.empty()) a["zone"] = zone;
        anti_portals_.push_back(a);
    }

    // A wall on the plane `axis` (0: x, 2: z) = `at` from `from` to `to` along the other
    // horizontal axis, on floor y0, with a doorway in the middle when asked; its anti-portal is
    // its mid-plane, inset, with the doorway (enlarged) as a hole.
    void wall(int axis, float at, float from, float to, float y0, bool doorway,
              const std::string& name) {
        const int along = axis == 0 ? 2 : 0;
        auto slab = [&](float a, float b, float ylo, float yhi, const std::string& part) {
            Vec3 lo, hi;
            lo[axis] = at - 0.5f * kWall;
            hi[axis] = at + 0.5f * kWall;
            lo[along] = a;
            hi[along] = b;
            lo.y = ylo;
            hi.y = yhi;
            box("wall", lo, hi, name + part);
        };
        const float mid = 0.5f * (from + to), y1 = y0 + kRoomHeight;
        std::vector<std::vector<Vec3>> holes;
        if (doorway) {
            float d0 = mid - 0.5f * kDoorWidth, d1 = mid + 0.5f * kDoorWidth;
            slab(from, d0, y0, y1, "");
            slab(d1, to, y0, y1, " (2)");
            slab(d0, d1, y0 + kDoorHeight, y1, " (lintel)");
            holes.push_back(plane_rectangle(axis, at, d0 - 0.05f, d1 + 0.05f, y0 - 0.05f,
                                            y0 + kDoorHeight + 0.05f));
        } else {
            slab(from, to, y0, y1, "");
        }
        anti_portal(name, plane_rectangle(axis, at, from + 0.1f, to - 0.1f, y0 + 0.05f, y1 - 0.05f),
                    holes);
    }

    // A vertical rectangle in the plane axis = at: `along` over the other horizontal axis, y up.
    static std::vector<Vec3> plane_rectangle(int axis, float at, float a0, float a1, float y0,
                                             float y1) {
        const int along = axis == 0 ? 2 : 0;
        auto point = [&](float a, float y) {
            Vec3 p;
            p[axis] = at;
            p[along] = a;
            p.y = y;
            return p;
        };
        return {point(a0, y0), point(a1, y0), point(a1, y1), point(a0, y1)};
    }

    void portal(const std::string& a, const std::string& b, const std::vector<Vec3>& v, bool open,
                const std::string& name) {
        portals_.push_back({{"name", name},
                            {"zones", Json::array({a, b})},
                            {"vertices", polygon(v)},
                            {"open", open}});
    }

    void add_doors() {
        for (size_t i = 0; i < rooms_.size(); ++i) {
            const Room& room = rooms_[i];
            // West (−x) and south (−z) sides: towards the neighbour, or the building's outside.
            for (int side = 0; side < 2; ++side) {
                int axis = side == 0 ? 0 : 2;
                int n = side == 0 ? index(room.floor, room.row, room.column - 1)
                                  : index(room.floor, room.row - 1, room.column);
                float at = side == 0 ? room.x0 : room.z0;
                float from = side == 0 ? room.z0 : room.x0;
                bool entrance = i == 0 && side == 1;
                // The spanning tree: west within a row, south from a row's first room.
                bool tree = n >= 0 && (side == 0 || room.column == 0);
                bool doorway = entrance || tree || (n >= 0 && rng_.next_float() < 0.5f);
                std::string name = room.zone + (side == 0 ? " west wall" : " south wall");
                if (n < 0 && !entrance) doorway = false;
                wall(axis, at, from, from + kRoomWidth, room.y0, doorway, name);
                if (!doorway) continue;
                float mid = from + 0.5f * kRoomWidth;
                auto opening =
                    plane_rectangle(axis, at, mid - 0.5f * kDoorWidth, mid + 0.5f * kDoorWidth,
                                    room.y0, room.y0 + kDoorHeight);
                bool open = entrance || tree || rng_.next_float() < 0.7f;
                std::string other = entrance ? "outdoors" : rooms_[size_t(n)].zone;
                portal(other, room.zone, opening, open, name + " door");
                if (!open) {
                    Vec3 lo = opening[0], hi = opening[2];
                    lo[axis] -= 0.05f;
                    hi[axis] += 0.05f;
                    box("door", glm::min(lo, hi), glm::max(lo, hi), name + " door (shut)");
                }
                if (side == 0) tree_[i].push_back(n), tree_[size_t(n)].push_back(int(i));
                if (side == 1 && tree && !entrance)
                    tree_[i].push_back(n), tree_[size_t(n)].push_back(int(i));
            }
            // East and north sides on the building's outside.
            if (index(room.floor, room.row, room.column + 1) < 0)
                wall(0, room.x0 + kRoomWidth, room.z0, room.z0 + kRoomWidth, room.y0, false,
                     room.zone + " east wall");
            if (index(room.floor, room.row + 1, room.column) < 0)
                wall(2, room.z0 + kRoomWidth, room.x0, room.x0 + kRoomWidth, room.y0, false,
                     room.zone + " north wall");
        }
    }

    bool has_stairwell(const Room& room) const {  // from this room up to the one above
        return room.floor + 1 < floors_ &&
               (room.row * columns_ + room.column) == (room.floor * 7) % per_floor_ &&
               index(room.floor + 1, room.row, room.column) >= 0;
    }

    void add_floors() {
        for (const Room& room : rooms_) {
            // The slab under the room, with a stairwell hole when the room below climbs here.
            const int below = room.floor > 0 ? index(room.floor - 1, room.row, room.column) : -1;
            const bool hole = below >= 0 && has_stairwell(rooms_[size_t(below)]);
            const float x0 = room.x0, z0 = room.z0, x1 = x0 + kRoomWidth, z1 = z0 + kRoomWidth;
            const float y = room.y0, cx = x0 + 0.5f * kRoomWidth, cz = z0 + 0.5f * kRoomWidth;
            const float h0x = cx - 0.5f * kStairwell, h1x = cx + 0.5f * kStairwell;
            const float h0z = cz - 0.5f * kStairwell, h1z = cz + 0.5f * kStairwell;
            const std::string name = room.zone + " floor";
            auto slab = [&](float ax, float az, float bx, float bz, const char* part) {
                box("floor", Vec3(ax, y - 0.5f * kWall, az), Vec3(bx, y + 0.5f * kWall, bz),
                    name + part);
            };
            std::vector<std::vector<Vec3>> holes;
            if (hole) {
                slab(x0, z0, h0x, z1, "");
                slab(h1x, z0, x1, z1, " (2)");
                slab(h0x, z0, h1x, h0z, " (3)");
                slab(h0x, h1z, h1x, z1, " (4)");
                holes.push_back(
                    horizontal_rectangle(y, h0x - 0.05f, h1x + 0.05f, h0z - 0.05f, h1z + 0.05f));
                portal(rooms_[size_t(below)].zone, room.zone,
                       horizontal_rectangle(y, h0x, h1x, h0z, h1z), true, name + " stairwell");
                tree_[size_t(below)].push_back(index(room.floor, room.row, room.column));
            } else {
                slab(x0, z0, x1, z1, "");
            }
            anti_portal(name, horizontal_rectangle(y, x0 + 0.1f, x1 - 0.1f, z0 + 0.1f, z1 - 0.1f),
                        holes);
            // The roof over the top floor.
            if (index(room.floor + 1, room.row, room.column) < 0)
                box("wall", Vec3(x0, y + kRoomHeight - 0.5f * kWall, z0),
                    Vec3(x1, y + kRoomHeight + 0.5f * kWall, z1), room.zone + " roof");
        }
    }

    void furnish(const Room& room) {
        const float cx = room.x0 + 0.5f * kRoomWidth, cz = room.z0 + 0.5f * kRoomWidth;
        const float y = room.y0 + 0.5f * kWall;
        float tx = room.x0 + 1.0f + 3.0f * rng_.next_float(),
              tz = room.z0 + 1.0f + 0.8f * rng_.next_float();
        box("table", Vec3(tx, y, tz), Vec3(tx + 1.2f, y + 0.75f, tz + 0.8f), room.zone + " table");
        objects_.push_back({{"type", "sphere"},
                            {"name", room.zone + " ball"},
                            {"material", "ball"},
                            {"center", vec(tx + 0.6f, y + 0.95f, tz + 0.4f)},
                            {"radius", 0.2}});
        if (rng_.next_float() < 0.5f) {
            float bx = room.x0 + 1.0f + 4.0f * rng_.next_float(), bz = cz + 1.0f;
            objects_.push_back({{"type", "sphere"},
                                {"name", room.zone + " big ball"},
                                {"material", "ball"},
                                {"center", vec(bx, y + 0.5f, bz)},
                                {"radius", 0.5}});
        }
        if (rng_.next_float() < 0.4f) {  // a pillar, its occluder a cross-section inside it
            float px = cx + 1.5f, pz = cz - 1.5f;
            box("wall", Vec3(px - 0.3f, y, pz - 0.3f),
                Vec3(px + 0.3f, room.y0 + kRoomHeight, pz + 0.3f), room.zone + " pillar");
            anti_portal(room.zone + " pillar",
                        plane_rectangle(0, px, pz - 0.25f, pz + 0.25f, y + 0.05f,
                                        room.y0 + kRoomHeight - 0.1f - 0.5f * kWall),
                        {}, room.zone);
        }
    }

    // The building's shell seen from outside, as the outdoors' anti-portals: each facade, each
    // roof and the ground floor's slab as few rectangles as the footprint allows, 5 cm inside
    // the outer walls (so they reach down into the ground floor's slab), in the roofs' and the
    // slab's mid-planes. Per-room anti-portals are too small to be among the few a frame uses.
    void add_shell_occluders() {
        const float inset = 0.05f;
        auto room = [&](int f, int r, int c) { return index(f, r, c) >= 0; };
        // Facades: on each side, each line of rooms without a neighbour there, over the floors.
        for (int side = 0; side < 4; ++side) {
            const int axis = side < 2 ? 0 : 2, step = side % 2 == 0 ? -1 : 1;
            const int lines = axis == 0 ? columns_ : rows_, along = axis == 0 ? rows_ : columns_;
            for (int line = 0; line < lines; ++line) {
                auto outer = [&](int f, int a) {
                    const int r = axis == 0 ? a : line, c = axis == 0 ? line : a;
                    return room(f, r, c) &&
                           !room(f, r + (axis == 2) * step, c + (axis == 0) * step);
                };
                const float face = float(line + (step > 0)) * kRoomWidth, at = face - step * inset;
                for (const CellRectangle& q : cell_rectangles(floors_, along, outer)) {
                    const float y0 = q.i0 == 0 ? -inset : float(q.i0) * kRoomHeight + inset;
                    std::vector<std::vector<Vec3>> holes;
                    if (side == 2 && line == 0 && q.i0 == 0 && q.j0 == 0) {  // the entrance
                        const float mid = 0.5f * kRoomWidth;
                        holes.push_back(plane_rectangle(2, at, mid - 0.5f * kDoorWidth - 0.05f,
                                                        mid + 0.5f * kDoorWidth + 0.05f, -0.05f,
                                                        kDoorHeight + 0.05f));
                    }
                    anti_portal("facade " + std::to_string(side) + "." + std::to_string(line),
                                plane_rectangle(axis, at, float(q.j0) * kRoomWidth + inset,
                                                float(q.j1) * kRoomWidth - inset, y0,
                                                float(q.i1) * kRoomHeight - inset),
                                holes, "outdoors");
                }
            }
        }
        auto horizontal = [&](const std::string& name, float y, const CellRectangle& q) {
            anti_portal(name,
                        horizontal_rectangle(
                            y, float(q.j0) * kRoomWidth + inset, float(q.j1) * kRoomWidth - inset,
                            float(q.i0) * kRoomWidth + inset, float(q.i1) * kRoomWidth - inset),
                        {}, "outdoors");
        };
        for (int f = 0; f < floors_; ++f)
            for (const CellRectangle& q : cell_rectangles(rows_, columns_, [&](int r, int c) {
                     return room(f, r, c) && !room(f + 1, r, c);
                 }))
                horizontal("roof " + std::to_string(f), float(f + 1) * kRoomHeight, q);
        for (const CellRectangle& q :
             cell_rectangles(rows_, columns_, [&](int r, int c) { return room(0, r, c); }))
            horizontal("ground floor", 0.0f, q);
    }

    void add_outdoors() {
        const float width = float(columns_) * kRoomWidth, depth = float(rows_) * kRoomWidth;
        const float margin = 80.0f, roof = float(floors_) * kRoomHeight;
        // The outdoors is the air around the building, and it reaches into the building's outer
        // walls, slabs and roofs by 1 cm only (kInto): the faces seen from outside belong to it,
        // the walls, floors and roofs inside that merely touch them do not (or every one of them
        // would be drawn from anywhere outdoors). It reaches kFar around, above and below, so a
        // camera anywhere near the level stands in it.
        const float in = 0.5f * kWall - kInto;
        const float w = width + in, d = depth + in;
        Json boxes = Json::array({
            {{"min", vec(-kFar, -kFar, -kFar)}, {"max", vec(width + kFar, kFar, -in)}},
            {{"min", vec(-kFar, -kFar, d)}, {"max", vec(width + kFar, kFar, depth + kFar)}},
            {{"min", vec(-kFar, -kFar, -in)}, {"max", vec(-in, kFar, d)}},
            {{"min", vec(w, -kFar, -in)}, {"max", vec(width + kFar, kFar, d)}},
            {{"min", vec(-in, roof + in, -in)}, {"max", vec(w, kFar, d)}},
            {{"min", vec(-in, -kFar, -in)}, {"max", vec(w, -in, d)}},
        });
        // The footprint's cells without a room, from the first floor that has none up: open
        // air, walled by the rooms beside them. Left in no zone, their walls would belong only
        // to rooms that the outdoors cannot see into, and vanish seen from outside. A box per
        // floor, into the walls of the rooms beside it by 1 cm, into the empty cells beside it
        // and the outdoors around the building by half a wall.
        for (int r = 0; r < rows_; ++r)
            for (int c = 0; c < columns_; ++c) {
                int first = 0;
                while (first < floors_ && index(first, r, c) >= 0) ++first;
                for (int f = first; f < floors_; ++f) {
                    auto reach = [&](int row, int column) {
                        return index(f, row, column) >= 0 ? -in : 0.5f * kWall;
                    };
                    const float x0 = float(c) * kRoomWidth, z0 = float(r) * kRoomWidth;
                    const float y0 = float(f) * kRoomHeight;
                    const float bottom = f > first ? y0 : f == 0 ? -0.5f * kWall : y0 + in;
                    boxes.push_back(
                        {{"min", vec(x0 - reach(r, c - 1), bottom, z0 - reach(r - 1, c))},
                         {"max",
                          vec(x0 + kRoomWidth + reach(r, c + 1), y0 + kRoomHeight + 0.5f * kWall,
                              z0 + kRoomWidth + reach(r + 1, c))}});
                }
            }
        zones_.push_back({{"name", "outdoors"}, {"boxes", boxes}});
        box("ground", Vec3(-margin, -0.6f, -margin), Vec3(width + margin, -0.5f * kWall, -0.01f),
            "ground");
        anti_portal("ground",
                    horizontal_rectangle(-0.35f, -margin + 0.1f, width + margin - 0.1f,
                                         -margin + 0.1f, -0.11f),
                    {});
        // A block of large buildings in front of the entrance, trees behind them.
        for (int i = 0; i < 4; ++i) {
            float x0 = -30.0f + 18.0f * float(i), z0 = -60.0f,
                  h = 12.0f + 10.0f * rng_.next_float();
            box("building", Vec3(x0, -0.1f, z0), Vec3(x0 + 12.0f, h, z0 + 12.0f),
                "building " + std::to_string(i));
            float cx = x0 + 6.0f, cz = z0 + 6.0f;
            anti_portal("building " + std::to_string(i) + " (x)",
                        plane_rectangle(0, cx, z0 + 0.5f, z0 + 11.5f, 0.0f, h - 0.5f), {});
            anti_portal("building " + std::to_string(i) + " (z)",
                        plane_rectangle(2, cz, x0 + 0.5f, x0 + 11.5f, 0.0f, h - 0.5f), {});
            objects_.push_back({{"type", "sphere"},
                                {"name", "tree " + std::to_string(i)},
                                {"material", "tree"},
                                {"center", vec(cx, 3, z0 - 8)},
                                {"radius", 3}});
        }
    }

    void add_camera_path() {
        path_ = Json::array();
        auto point = [&](Vec3 eye, Vec3 at) {
            path_.push_back(
                {{"eye", vec(eye.x, eye.y, eye.z)}, {"look_at", vec(at.x, at.y, at.z)}});
        };
        auto centre = [&](int i) {
            const Room& r = rooms_[size_t(i)];
            return Vec3(r.x0 + 0.5f * kRoomWidth, r.y0 + kEye, r.z0 + 0.5f * kRoomWidth);
        };
        const Vec3 entrance(0.5f * kRoomWidth, kEye, 0.0f);
        point(Vec3(-20, kEye, -45), entrance);
        point(entrance - Vec3(0, 0, 8), entrance);
        point(entrance, centre(0));
        // A walk along the tree of open doors and stairwells, never back to where it came from.
        std::vector<uint8_t> seen(rooms_.size(), 0);
        int at = 0, steps = std::min<int>(int(rooms_.size()), 24);
        seen[0] = 1;
        for (int s = 0; s < steps; ++s) {
            int next = -1;
            for (int n : tree_[size_t(at)])
                if (n >= 0 && !seen[size_t(n)]) {
                    next = n;
                    break;
                }
            Vec3 here = centre(at);
            if (next < 0) break;
            seen[size_t(next)] = 1;
            Vec3 there = centre(next);
            // Up a stairwell the camera looks ahead, not straight up.
            bool climb = rooms_[size_t(next)].floor != rooms_[size_t(at)].floor;
            point(here, climb ? there + Vec3(2.0f, 0.0f, 1.0f) : there);
            at = next;
        }
        point(centre(at), centre(at) + Vec3(1, 0, 1));
    }

    Rng rng_;
    int floors_, per_floor_, columns_, rows_;
    std::vector<Room> rooms_;
    std::vector<std::vector<int>> tree_;  // open doors and stairwells between rooms
    Json level_, objects_, zones_, portals_, anti_portals_, path_;
};

}  // namespace

nlohmann::ordered_json generate_level(int rooms, uint64_t seed) {
    LevelWriter writer(std::max(1, rooms), seed);
    return writer.write();
}

nlohmann::ordered_json geometry_only(nlohmann::ordered_json level) {
    for (const char* key : {"zones", "portals", "anti_portals"}) level.erase(key);
    return level;
}

}  // namespace glint
