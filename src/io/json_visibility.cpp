#include "io/json_visibility.h"

namespace glint {

namespace {

int32_t zone_index(const VisibilityLevel& level, const JsonValue& name) {
    std::string n = name.as_string();
    for (size_t i = 0; i < level.zones.size(); ++i)
        if (level.zones[i].name == n) return int32_t(i);
    name.fail("no zone is called '" + n + "'");
}

// At least three distinct vertices in one plane, turning the same way at every corner; a
// vertex that repeats the one before it is refused (its edge has no direction: the planes the
// culler builds on it would be NaN).
std::vector<Vec3> read_convex_polygon(const JsonValue& v) {
    size_t n = v.size();
    if (n < 3) v.fail("a polygon needs at least 3 vertices");
    std::vector<Vec3> p;
    for (size_t i = 0; i < n; ++i) p.push_back(v.at(i).as_vec3());
    float size = 0.0f;
    for (Vec3 q : p) size = std::max(size, glm::length(q - p[0]));
    for (size_t i = 0; i < n; ++i)
        if (!(glm::length(p[i] - p[(i + n - 1) % n]) > 1e-6f * size))
            v.at(i).fail("this vertex repeats the one before it (a degenerate polygon)");
    Vec3 normal = newell_vector(p);
    float length = glm::length(normal);
    if (!(length > 1e-6f * size * size)) v.fail("polygon has zero area");
    normal /= length;
    for (size_t i = 0; i < n; ++i) {
        if (std::fabs(glm::dot(p[i] - p[0], normal)) > 1e-3f * size)
            v.at(i).fail("polygon vertices are not in one plane");
        Vec3 turn = glm::cross(p[(i + 1) % n] - p[i], p[(i + 2) % n] - p[(i + 1) % n]);
        if (glm::dot(turn, normal) < -1e-6f * size * size)
            v.at((i + 1) % n).fail("polygon is not convex at this vertex");
    }
    return p;
}

}  // namespace

void read_zones(const JsonValue& zones, VisibilityLevel& level) {
    for (size_t i = 0; i < zones.size(); ++i) {
        JsonValue z = zones.at(i);
        z.only_keys({"name", "boxes"});
        Zone zone;
        zone.name = z.at("name").as_string();
        for (const Zone& other : level.zones)
            if (other.name == zone.name)
                z.at("name").fail("two zones are called '" + zone.name + "'");
        JsonValue boxes = z.at("boxes");
        if (boxes.size() == 0) boxes.fail("a zone needs at least one box");
        for (size_t b = 0; b < boxes.size(); ++b) {
            JsonValue box = boxes.at(b);
            box.only_keys({"min", "max"});
            Bounds3 bounds;
            bounds.min = box.at("min").as_vec3();
            bounds.max = box.at("max").as_vec3();
            if (!(bounds.min.x < bounds.max.x && bounds.min.y < bounds.max.y &&
                  bounds.min.z < bounds.max.z))
                box.fail("box needs min < max on every axis");
            zone.boxes.push_back(bounds);
        }
        level.zones.push_back(std::move(zone));
    }
}

void read_portals(const JsonValue& portals, VisibilityLevel& level) {
    for (size_t i = 0; i < portals.size(); ++i) {
        JsonValue v = portals.at(i);
        v.only_keys({"name", "zones", "vertices", "open"});
        Portal p;
        p.name = v.get_string("name", "portal " + std::to_string(i));
        JsonValue zones = v.at("zones");
        if (zones.size() != 2) zones.fail("a portal joins exactly two zones");
        p.zones[0] = zone_index(level, zones.at(size_t(0)));
        p.zones[1] = zone_index(level, zones.at(size_t(1)));
        if (p.zones[0] == p.zones[1]) zones.fail("a portal joins two different zones");
        p.vertices = read_convex_polygon(v.at("vertices"));
        p.open = v.get_bool("open", true);
        level.portals.push_back(std::move(p));
    }
}

void read_anti_portals(const JsonValue& anti_portals, VisibilityLevel& level) {
    for (size_t i = 0; i < anti_portals.size(); ++i) {
        JsonValue v = anti_portals.at(i);
        v.only_keys({"name", "vertices", "holes", "zone"});
        AntiPortal a;
        a.name = v.get_string("name", "anti-portal " + std::to_string(i));
        a.vertices = read_convex_polygon(v.at("vertices"));
        const Vec3 normal = polygon_normal(a.vertices);
        float size = glm::length(a.vertices[1] - a.vertices[0]);
        if (auto holes = v.find("holes"))
            for (size_t h = 0; h < holes->size(); ++h) {
                std::vector<Vec3> hole = read_convex_polygon(holes->at(h));
                for (Vec3 q : hole)
                    if (std::fabs(glm::dot(q - a.vertices[0], normal)) > 1e-3f * size)
                        holes->at(h).fail("a hole must lie in its anti-portal's plane");
                a.holes.push_back(std::move(hole));
            }
        if (auto zone = v.find("zone")) a.zone = zone_index(level, *zone);
        level.anti_portals.push_back(std::move(a));
    }
}

void read_camera_path(const JsonValue& path, VisibilityLevel& level) {
    for (size_t i = 0; i < path.size(); ++i) {
        JsonValue p = path.at(i);
        p.only_keys({"eye", "look_at"});
        CameraPathPoint point{p.at("eye").as_vec3(), p.at("look_at").as_vec3()};
        if (glm::length(point.look_at - point.eye) == 0.0f)
            p.fail("'eye' and 'look_at' are the same point");
        level.camera_path.push_back(point);
    }
}

namespace {

nlohmann::ordered_json point_json(Vec3 p) { return nlohmann::ordered_json::array({p.x, p.y, p.z}); }

nlohmann::ordered_json polygon_json(const std::vector<Vec3>& polygon) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (Vec3 p : polygon) out.push_back(point_json(p));
    return out;
}

}  // namespace

nlohmann::ordered_json visibility_json(const VisibilityLevel& level) {
    nlohmann::ordered_json zones = nlohmann::ordered_json::array(),
                           portals = nlohmann::ordered_json::array(),
                           anti_portals = nlohmann::ordered_json::array();
    for (const Zone& zone : level.zones) {
        nlohmann::ordered_json boxes = nlohmann::ordered_json::array();
        for (const Bounds3& b : zone.boxes)
            boxes.push_back({{"min", point_json(b.min)}, {"max", point_json(b.max)}});
        zones.push_back({{"name", zone.name}, {"boxes", boxes}});
    }
    for (const Portal& p : level.portals)
        portals.push_back(
            {{"name", p.name},
             {"zones",
              {level.zones[size_t(p.zones[0])].name, level.zones[size_t(p.zones[1])].name}},
             {"vertices", polygon_json(p.vertices)},
             {"open", p.open}});
    for (const AntiPortal& a : level.anti_portals) {
        nlohmann::ordered_json entry = {{"name", a.name}, {"vertices", polygon_json(a.vertices)}};
        if (!a.holes.empty()) {
            nlohmann::ordered_json holes = nlohmann::ordered_json::array();
            for (const auto& hole : a.holes) holes.push_back(polygon_json(hole));
            entry["holes"] = holes;
        }
        if (a.zone >= 0) entry["zone"] = level.zones[size_t(a.zone)].name;
        anti_portals.push_back(entry);
    }
    return {{"zones", zones}, {"portals", portals}, {"anti_portals", anti_portals}};
}

}  // namespace glint
