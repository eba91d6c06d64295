#include "io/json_scene_loader.h"

#include <filesystem>
#include <map>

#include "io/environment_map.h"
#include "io/file_reader.h"
#include "io/gltf_loader.h"
#include "io/image_io.h"
#include "io/json_fog.h"
#include "io/json_value.h"
#include "io/json_visibility.h"
#include "io/obj_loader.h"
#include "io/ply_loader.h"

namespace glint {

namespace {

namespace fs = std::filesystem;

class JsonSceneReader {
  public:
    JsonSceneReader(const std::string& base_dir, Scene& scene, Diagnostics& diagnostics,
                    RenderSection* render)
        : base_dir_(base_dir), scene_(scene), diagnostics_(diagnostics), render_(render) {}

    void read(const JsonValue& root) {
        root.only_keys({"render", "camera", "ambient", "fog", "materials", "lights", "objects",
                        "zones", "portals", "anti_portals", "camera_path", "environment"});
        if (auto v = root.find("render")) read_render(*v);
        if (auto v = root.find("environment")) read_environment(*v);
        if (auto v = root.find("materials")) read_materials(*v);
        scene_.ambient_light = root.get_color("ambient", scene_.ambient_light);
        if (auto v = root.find("fog")) scene_.fog = read_fog(*v);
        if (auto v = root.find("lights"))
            for (size_t i = 0; i < v->size(); ++i) read_light(v->at(i));
        // The scene's own camera comes before the objects so that a glTF file's camera, which
        // is used only when the scene has none, cannot replace it.
        if (auto v = root.find("camera")) read_camera(*v);
        if (auto v = root.find("objects"))
            for (size_t i = 0; i < v->size(); ++i) read_object(v->at(i));
        VisibilityLevel& level = scene_.level;
        if (auto v = root.find("zones")) read_zones(*v, level);
        if (auto v = root.find("portals")) read_portals(*v, level);
        if (auto v = root.find("anti_portals")) read_anti_portals(*v, level);
        if (auto v = root.find("camera_path")) read_camera_path(*v, level);
    }

  private:
    std::string resolve(const std::string& relative) const {
        fs::path p(relative);
        return (p.is_absolute() ? p : fs::path(base_dir_) / p).lexically_normal().string();
    }

    void read_render(const JsonValue& v) {
        if (!v.is_object()) v.fail("expected an object");
        scene_.background = v.get_color("background", scene_.background);
        if (render_) *render_ = RenderSection{v.raw(), v.file()};
    }

    void read_environment(const JsonValue& v) {
        v.only_keys({"map", "intensity", "rotation"});
        const float intensity = v.get_float("intensity", 1.0f);
        if (!(intensity >= 0.0f && std::isfinite(intensity)))
            v.at("intensity").fail("must be a finite number, not negative");
        const float rotation = v.get_float("rotation", 0.0f);
        if (!std::isfinite(rotation)) v.at("rotation").fail("must be finite (degrees)");
        const std::string map = v.get_string("map", "");
        if (map.empty()) v.fail("'map' (an .hdr, .exr or .pfm file) is required");
        set_environment_map(scene_, resolve(map), intensity, rotation, diagnostics_);
    }

    void read_camera(const JsonValue& v) {
        v.only_keys({"eye", "look_at", "up", "matrix", "fov", "near", "far", "aspect", "projection",
                     "ortho_height", "aperture_radius", "focus_distance"});
        float fov = v.get_float("fov", 45.0f);
        if (!(fov > 0.0f && fov < 180.0f)) v.at("fov").fail("must be between 0 and 180 degrees");
        Camera camera;
        if (auto m = v.find("matrix")) {
            if (v.has("eye") || v.has("look_at") || v.has("up"))
                v.fail("give either 'matrix' or 'eye'/'look_at'/'up', not both");
            camera.world_from_view = m->as_matrix();
            if (std::fabs(glm::determinant(Mat3(camera.world_from_view))) < 1e-12f)
                m->fail("camera matrix is singular");
            camera.vertical_fov_degrees = fov;
        } else {
            Vec3 eye = v.get_vec3("eye", Vec3(0, 0, 5));
            Vec3 target = v.get_vec3("look_at", Vec3(0.0f));
            Vec3 up = v.get_vec3("up", Vec3(0, 1, 0));
            if (glm::length(target - eye) == 0.0f) v.fail("'eye' and 'look_at' are the same point");
            if (glm::length(glm::cross(target - eye, up)) == 0.0f)
                v.fail("'up' is parallel to the viewing direction");
            camera = Camera::look_at(eye, target, up, fov);
        }
        if (auto p = v.find("projection"))
            camera.projection =
                parse_named(kProjectionNames, p->as_string(), "projection", v.file(), p->pointer());
        camera.ortho_height = v.get_positive("ortho_height", camera.ortho_height);
        if (auto a = v.find("aperture_radius")) {
            camera.aperture_radius = a->as_float();
            if (!(camera.aperture_radius >= 0.0f && std::isfinite(camera.aperture_radius)))
                a->fail("must be a finite number, not negative");
        }
        camera.focus_distance = v.get_positive("focus_distance", camera.focus_distance);
        if (camera.aperture_radius > 0.0f && camera.projection != Projection::kPerspective)
            v.at("aperture_radius").fail("a thin lens needs the perspective projection");
        camera.near_clip = v.get_positive("near", camera.near_clip);
        camera.far_clip = v.get_positive("far", camera.far_clip);
        if (!(camera.far_clip > camera.near_clip)) v.fail("'far' must be greater than 'near'");
        if (v.has("aspect"))
            diagnostics_.warn(v.file() + ":" + v.pointer() +
                              "/aspect: ignored; pixels are square, so the image's width and "
                              "height give the view's shape");
        scene_.camera = camera;
        scene_.has_camera = true;
    }

    Material read_material(const JsonValue& v, const std::string& name) {
        v.only_keys({"base_color", "base_color_texture", "ambient", "diffuse", "specular",
                     "shininess", "emission", "two_sided_emission", "reflectivity", "transmission",
                     "ior", "metallic", "roughness", "one_sided", "unlit"});
        Material m;
        m.name = name;
        m.set_base_color(v.get_color("base_color", m.base_color));
        m.ambient = v.get_color("ambient", m.base_color);
        m.diffuse = v.get_color("diffuse", m.base_color);
        m.specular = v.get_color("specular", m.specular);
        m.shininess = unit_or_more(v, "shininess", m.shininess, 0.0f, 1e6f);
        m.emission = v.get_color("emission", m.emission);
        m.two_sided_emission = v.get_bool("two_sided_emission", false);
        m.reflectivity = unit_or_more(v, "reflectivity", m.reflectivity, 0.0f, 1.0f);
        m.transmission = unit_or_more(v, "transmission", m.transmission, 0.0f, 1.0f);
        m.ior = unit_or_more(v, "ior", m.ior, 1.0f, 10.0f);
        m.metallic = unit_or_more(v, "metallic", m.metallic, 0.0f, 1.0f);
        m.roughness = unit_or_more(v, "roughness", m.roughness, 0.0f, 1.0f);
        m.metallic_roughness = v.has("metallic") || v.has("roughness");
        m.one_sided = v.get_bool("one_sided", false);
        m.unlit = v.get_bool("unlit", false);
        if (auto t = v.find("base_color_texture")) m.base_color_map.texture = read_texture_ref(*t);
        return m;
    }

    static float unit_or_more(const JsonValue& v, const char* key, float fallback, float lo,
                              float hi) {
        auto f = v.find(key);
        if (!f) return fallback;
        float x = f->as_float();
        if (x < lo || x > hi)
            f->fail("must be between " + std::to_string(lo) + " and " + std::to_string(hi));
        return x;
    }

    int32_t read_texture_ref(const JsonValue& v) {
        std::string path = resolve(v.as_string());
        try {
            scene_.textures.push_back(read_texture(path, true));
            return int32_t(scene_.textures.size() - 1);
        } catch (const std::exception& e) {
            diagnostics_.warn(v.file() + ":" + v.pointer() +
                              ": texture not loaded, using the base colour (" + e.what() + ")");
            return -1;
        }
    }

    void read_materials(const JsonValue& v) {
        if (!v.is_object()) v.fail("expected an object mapping material names to materials");
        for (auto it = v.raw().begin(); it != v.raw().end(); ++it) {
            JsonValue entry = *v.find(it.key().c_str());
            named_materials_[it.key()] = scene_.add_material(read_material(entry, it.key()));
        }
    }

    int32_t material_ref(const JsonValue& v) {
        if (v.is_string()) {
            auto it = named_materials_.find(v.as_string());
            if (it == named_materials_.end()) v.fail("no material named '" + v.as_string() + "'");
            return it->second;
        }
        return scene_.add_material(read_material(v, "inline " + v.pointer()));
    }

    void read_light(const JsonValue& v) {
        v.only_keys({"type", "position", "direction", "color", "intensity", "ambient", "specular",
                     "attenuation", "inner_angle", "outer_angle", "range"});
        Light light;
        std::string type = v.at("type").as_string();
        if (type == "point")
            light.type = LightType::kPoint;
        else if (type == "directional")
            light.type = LightType::kDirectional;
        else if (type == "spot")
            light.type = LightType::kSpot;
        else
            v.at("type").fail("unknown light type '" + type + "' (point, directional, spot)");

        if (light.type != LightType::kDirectional) light.position = v.at("position").as_vec3();
        if (light.type != LightType::kPoint) {
            Vec3 d = v.at("direction").as_vec3();
            if (glm::length(d) == 0.0f) v.at("direction").fail("direction must not be zero");
            light.direction = glm::normalize(d);
        }
        light.color = v.get_color("color", light.color);
        light.intensity = v.get_float("intensity", light.intensity);
        if (light.intensity < 0.0f) v.at("intensity").fail("must not be negative");
        light.ambient = v.get_color("ambient", light.ambient);
        light.specular = v.get_color("specular", light.color);
        if (auto a = v.find("attenuation")) {
            light.attenuation = a->as_vec3();
            Vec3 att = light.attenuation;
            if (att.x < 0 || att.y < 0 || att.z < 0 || att.x + att.y + att.z == 0.0f)
                a->fail("attenuation (c, l, q) must be non-negative and not all zero");
        }
        if (light.type == LightType::kSpot) {
            float inner = v.get_float("inner_angle", 0.0f),
                  outer = v.get_float("outer_angle", 45.0f);
            if (!(inner >= 0.0f && inner <= outer && outer > 0.0f && outer <= 90.0f))
                v.fail("spot angles need 0 <= inner_angle <= outer_angle <= 90 degrees");
            light.inner_cone = glm::radians(inner);
            light.outer_cone = glm::radians(outer);
        }
        light.range = v.get_float("range", 0.0f);
        if (light.range < 0.0f) v.at("range").fail("must not be negative");
        scene_.lights.push_back(light);
    }

    Transform read_transform(const JsonValue& v) {
        if (v.is_array()) {
            Transform t = Transform::from_matrix(v.as_matrix());
            if (std::fabs(glm::determinant(Mat3(t.matrix))) < 1e-20f) v.fail("matrix is singular");
            return t;
        }
        v.only_keys({"translate", "rotate", "scale"});
        Transform t;
        if (auto tr = v.find("translate")) t = Transform::translate(tr->as_vec3());
        if (auto r = v.find("rotate")) {
            r->only_keys({"axis", "degrees"});
            Vec3 axis = r->at("axis").as_vec3();
            if (glm::length(axis) == 0.0f) r->at("axis").fail("rotation axis must not be zero");
            t = t * Transform::rotate(r->at("degrees").as_float(), axis);
        }
        if (auto s = v.find("scale")) {
            Vec3 f = s->raw().is_number() ? Vec3(s->as_float()) : s->as_vec3();
            if (f.x == 0.0f || f.y == 0.0f || f.z == 0.0f)
                s->fail("scale factors must not be zero");
            t = t * Transform::scale(f);
        }
        return t;
    }

    void read_object(const JsonValue& v) {
        std::string type = v.at("type").as_string();
        Instance inst;
        inst.name = v.get_string("name", type);
        if (auto t = v.find("transform")) inst.world_from_object = read_transform(*t);
        inst.dynamic = v.get_bool("dynamic", false);
        std::optional<JsonValue> material = v.find("material");

        if (type == "gltf" || type == "obj" || type == "ply") {
            v.only_keys({"type", "name", "file", "transform", "material"});
            ImportOptions options;
            options.world_from_file = inst.world_from_object;
            if (material) options.material_override = material_ref(*material);
            options.import_camera = !scene_.has_camera;
            std::string file = resolve(v.at("file").as_string());
            if (type == "gltf")
                load_gltf(file, options, scene_, diagnostics_);
            else if (type == "ply")
                load_ply(file, options, scene_, diagnostics_);
            else
                load_obj(file, options, scene_, diagnostics_);
            return;
        }
        inst.material = material ? material_ref(*material) : 0;
        if (type == "sphere") {
            v.only_keys({"type", "name", "transform", "material", "center", "radius", "dynamic"});
            Sphere s;
            s.center = v.get_vec3("center", s.center);
            s.radius = v.get_positive("radius", s.radius);
            inst.kind = ShapeKind::kSphere;
            inst.shape = uint32_t(scene_.spheres.size());
            scene_.spheres.push_back(s);
        } else if (type == "plane") {
            v.only_keys({"type", "name", "transform", "material", "point", "normal", "dynamic"});
            Plane p;
            p.point = v.get_vec3("point", p.point);
            Vec3 n = v.get_vec3("normal", p.normal);
            if (glm::length(n) == 0.0f) v.at("normal").fail("normal must not be zero");
            p.normal = glm::normalize(n);
            inst.kind = ShapeKind::kPlane;
            inst.shape = uint32_t(scene_.planes.size());
            scene_.planes.push_back(p);
        } else if (type == "polygon") {
            v.only_keys({"type", "name", "transform", "material", "vertices", "dynamic"});
            inst.kind = ShapeKind::kPolygon;
            inst.shape = read_polygon(v.at("vertices"));
        } else if (type == "box") {
            v.only_keys({"type", "name", "transform", "material", "min", "max", "dynamic"});
            Box b;
            b.min = v.get_vec3("min", b.min);
            b.max = v.get_vec3("max", b.max);
            if (!(b.min.x < b.max.x && b.min.y < b.max.y && b.min.z < b.max.z))
                v.fail("box needs min < max on every axis");
            inst.kind = ShapeKind::kBox;
            inst.shape = uint32_t(scene_.boxes.size());
            scene_.boxes.push_back(b);
        } else {
            v.at("type").fail("unknown object type '" + type +
                              "' (sphere, plane, polygon, box, gltf, obj, ply)");
        }
        scene_.instances.push_back(inst);
    }

    uint32_t read_polygon(const JsonValue& v) {
        size_t n = v.size();
        if (n < 3) v.fail("a polygon needs at least 3 vertices");
        std::vector<Vec3> vertices;
        for (size_t i = 0; i < n; ++i) vertices.push_back(v.at(i).as_vec3());
        uint32_t index = scene_.add_polygon(vertices);
        const Polygon& p = scene_.polygons[index];
        if (glm::length(p.normal) == 0.0f) v.fail("polygon has zero area");
        for (Vec3 q : vertices) {
            float off_plane = std::fabs(glm::dot(q - vertices[0], p.normal));
            float size = glm::length(q - vertices[0]) + 1e-20f;
            if (off_plane > 1e-3f * size) v.fail("polygon vertices are not in one plane");
        }
        return index;
    }

    std::string base_dir_;
    Scene& scene_;
    Diagnostics& diagnostics_;
    RenderSection* render_;
    std::map<std::string, int32_t> named_materials_;
};

}  // namespace

void load_json_scene_from_string(const std::string& text, const std::string& source_name,
                                 const std::string& base_dir, Scene& scene,
                                 Diagnostics& diagnostics, RenderSection* render) {
    nlohmann::json document = parse_json(text, source_name);
    JsonValue root(document, source_name);
    if (!root.is_object()) root.fail("a scene file must hold a JSON object");
    JsonSceneReader(base_dir, scene, diagnostics, render).read(root);
}

void load_json_scene(const std::string& path, Scene& scene, Diagnostics& diagnostics,
                     RenderSection* render) {
    std::string text = read_file(path);
    std::string base = fs::path(path).parent_path().string();
    load_json_scene_from_string(text, path, base.empty() ? "." : base, scene, diagnostics, render);
}

}  // namespace glint
