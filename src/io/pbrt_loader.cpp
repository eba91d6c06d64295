#include "io/pbrt_loader.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "io/file_reader.h"
#include "io/pbrt_tokens.h"
#include "io/ply_loader.h"

namespace glint {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxIncludeDepth = 16;

struct GraphicsState {
    glm::dmat4 ctm{1.0};
    int32_t material = 0;
    std::optional<Color> area_light;  // emitted radiance of the shapes that follow
    bool two_sided_light = false;
    bool reverse_orientation = false;
};

// An integer parameter within [min, max], checked before it is converted (a huge or fractional
// number would not fit an int, or be silently rounded).
int whole_number(const PbrtParameters& p, const std::string& name, int fallback, int min, int max,
                 const std::string& source, const std::string& line) {
    const double v = p.number(name, fallback);
    if (!(v >= min && v <= max) || v != std::floor(v))
        throw InputError(source, line,
                         "\"" + name + "\" must be a whole number from " + std::to_string(min) +
                             " to " + std::to_string(max));
    return int(v);
}

// F0 of a conductor of complex index η + ik at normal incidence.
float conductor_f0(double eta, double k) {
    return float(((eta - 1) * (eta - 1) + k * k) / ((eta + 1) * (eta + 1) + k * k));
}

// glint's roughness r (α = r²) for pbrt's roughness parameter, which is α itself, or with
// remaproughness (the default) √roughness = α.
float glint_roughness(const PbrtParameters& p) {
    const double u = p.number("uroughness", p.number("roughness", 0.0));
    const double v = p.number("vroughness", p.number("roughness", 0.0));
    const double alpha_parameter = 0.5 * (u + v);
    const double alpha = p.boolean("remaproughness", true)
                             ? std::sqrt(std::max(0.0, alpha_parameter))
                             : alpha_parameter;
    return float(std::sqrt(std::clamp(alpha, 0.0, 1.0)));
}

class PbrtImporter {
  public:
    PbrtImporter(Scene& scene, Diagnostics& diagnostics, RenderSection* render)
        : scene_(scene), diagnostics_(diagnostics), render_(render) {}

    void read_file_tokens(const std::string& path, int depth) {
        if (depth > kMaxIncludeDepth)
            throw InputError(path, "",
                             "Include nests deeper than " + std::to_string(kMaxIncludeDepth));
        read_tokens(read_file(path), path, fs::path(path).parent_path().string(), depth);
    }

    // `dir` is where the text's Include and plymesh file names are relative to.
    void read_tokens(const std::string& text, const std::string& path, const std::string& dir,
                     int depth) {
        const std::vector<PbrtToken> tokens = tokenize_pbrt(text, path);
        size_t pos = 0;
        while (pos < tokens.size()) {
            const PbrtToken& t = tokens[pos++];
            if (t.kind != PbrtToken::Kind::kWord)
                throw InputError(path, std::to_string(t.line),
                                 "expected a directive, found '" + t.text + "'");
            directive(t, tokens, pos, path, dir, depth);
        }
    }

    void finish(const std::string& path) {
        if (!camera_seen_) return;
        Camera camera = camera_;
        // pbrt's screen window spans [−1, 1] along the shorter image side.
        if (camera.projection == Projection::kOrthographic)
            camera.ortho_height = height_ > width_ ? 2.0f * float(height_) / float(width_) : 2.0f;
        // pbrt's camera space looks down +z (left-handed); glint's down −z: flip z.
        const glm::dmat4 world_from_camera = glm::inverse(camera_from_world_);
        camera.world_from_view =
            Mat4(world_from_camera * glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 1, 0, 0),
                                                glm::dvec4(0, 0, -1, 0), glm::dvec4(0, 0, 0, 1)));
        if (!is_finite(Vec3(camera.world_from_view[3])))
            throw InputError(path, "Camera", "the camera transform is singular");
        // pbrt's fov spans the shorter image side.
        double fov = camera_fov_;
        if (height_ > width_)
            fov = 2.0 * glm::degrees(std::atan(std::tan(glm::radians(0.5 * fov)) * double(height_) /
                                               double(width_)));
        camera.vertical_fov_degrees = float(fov);
        scene_.camera = camera;
        scene_.has_camera = true;
        if (render_) {
            render_->value["width"] = width_;
            render_->value["height"] = height_;
            render_->file = path;
        }
    }

  private:
    void warn_once(const std::string& source, const std::string& what) {
        if (warned_.insert(what).second) diagnostics_.warn(source + ": " + what);
    }
    void warn_unused(const std::string& source, const std::string& directive,
                     const PbrtParameters& p) {
        for (const std::string& name : p.unused())
            warn_once(source, directive + ": parameter \"" + name + "\" is not supported; ignored");
    }

    std::vector<double> numbers(const std::vector<PbrtToken>& tokens, size_t& pos, size_t count,
                                const std::string& source, const PbrtToken& at) {
        std::vector<double> out;
        bool bracket = pos < tokens.size() && tokens[pos].kind == PbrtToken::Kind::kOpen;
        if (bracket) ++pos;
        while (out.size() < count && pos < tokens.size() &&
               tokens[pos].kind == PbrtToken::Kind::kNumber)
            out.push_back(tokens[pos++].number);
        if (bracket) {
            if (pos >= tokens.size() || tokens[pos].kind != PbrtToken::Kind::kClose)
                throw InputError(source, std::to_string(at.line),
                                 at.text + " expects " + std::to_string(count) + " numbers in [ ]");
            ++pos;
        }
        if (out.size() != count)
            throw InputError(source, std::to_string(at.line),
                             at.text + " expects " + std::to_string(count) + " numbers");
        return out;
    }

    std::string name_of(const std::vector<PbrtToken>& tokens, size_t& pos,
                        const std::string& source, const PbrtToken& at) {
        if (pos >= tokens.size() || tokens[pos].kind != PbrtToken::Kind::kString)
            throw InputError(source, std::to_string(at.line), at.text + " expects a quoted name");
        return tokens[pos++].text;
    }

    void directive(const PbrtToken& t, const std::vector<PbrtToken>& tokens, size_t& pos,
                   const std::string& source, const std::string& dir, int depth) {
        const std::string& d = t.text;
        const std::string line = std::to_string(t.line);
        GraphicsState& g = state_;
        auto apply = [&](const glm::dmat4& m) { g.ctm = g.ctm * m; };
        if (d == "AttributeBegin" || d == "TransformBegin") {
            stack_.push_back(g);
        } else if (d == "AttributeEnd" || d == "TransformEnd") {
            if (stack_.empty()) throw InputError(source, line, d + " without a matching begin");
            g = stack_.back();
            stack_.pop_back();
        } else if (d == "Identity") {
            g.ctm = glm::dmat4(1.0);
        } else if (d == "Translate") {
            auto v = numbers(tokens, pos, 3, source, t);
            apply(glm::translate(glm::dmat4(1.0), glm::dvec3(v[0], v[1], v[2])));
        } else if (d == "Scale") {
            auto v = numbers(tokens, pos, 3, source, t);
            apply(glm::scale(glm::dmat4(1.0), glm::dvec3(v[0], v[1], v[2])));
        } else if (d == "Rotate") {
            auto v = numbers(tokens, pos, 4, source, t);
            glm::dvec3 axis(v[1], v[2], v[3]);
            if (glm::length(axis) == 0.0)
                throw InputError(source, line, "Rotate about a zero axis");
            apply(glm::rotate(glm::dmat4(1.0), glm::radians(v[0]), glm::normalize(axis)));
        } else if (d == "LookAt") {
            auto v = numbers(tokens, pos, 9, source, t);
            glm::dvec3 eye(v[0], v[1], v[2]), look(v[3], v[4], v[5]), up(v[6], v[7], v[8]);
            glm::dvec3 dir_ = glm::normalize(look - eye);
            glm::dvec3 right = glm::cross(glm::normalize(up), dir_);
            if (!(glm::length(right) > 0.0) || !std::isfinite(glm::length(dir_)))
                throw InputError(source, line, "LookAt with 'up' along the view or eye = look");
            right = glm::normalize(right);
            glm::dvec3 new_up = glm::cross(dir_, right);
            glm::dmat4 world_from_camera(glm::dvec4(right, 0), glm::dvec4(new_up, 0),
                                         glm::dvec4(dir_, 0), glm::dvec4(eye, 1));
            apply(glm::inverse(world_from_camera));
        } else if (d == "Transform" || d == "ConcatTransform") {
            auto v = numbers(tokens, pos, 16, source, t);
            glm::dmat4 m;
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) m[c][r] = v[size_t(4 * c + r)];
            if (d == "Transform")
                g.ctm = m;
            else
                apply(m);
        } else if (d == "ReverseOrientation") {
            g.reverse_orientation = !g.reverse_orientation;
        } else if (d == "WorldBegin") {
            g.ctm = glm::dmat4(1.0);
        } else if (d == "Include" || d == "Import") {
            const std::string file = name_of(tokens, pos, source, t);
            fs::path p(file);
            read_file_tokens((p.is_absolute() ? p : fs::path(dir) / p).string(), depth + 1);
        } else {
            // Directives with a quoted type and a parameter list.
            std::string type;
            if (pos < tokens.size() && tokens[pos].kind == PbrtToken::Kind::kString &&
                tokens[pos].text.find(' ') == std::string::npos)
                type = tokens[pos++].text;
            PbrtParameters p = read_pbrt_parameters(tokens, pos, source);
            typed_directive(d, type, p, source, dir, line);
        }
    }

    void typed_directive(const std::string& d, const std::string& type, const PbrtParameters& p,
                         const std::string& source, const std::string& dir,
                         const std::string& line) {
        GraphicsState& g = state_;
        if (d == "Camera") {
            camera_ = Camera{};
            if (type == "orthographic") {
                camera_.projection = Projection::kOrthographic;
            } else if (type == "spherical" && p.string("mapping", "equalarea") == "equirect") {
                camera_.projection = Projection::kEquirectangular;
            } else if (type != "perspective") {
                warn_once(source,
                          "Camera \"" + type + "\"" +
                              (type == "spherical" ? " with mapping other than \"equirect\"" : "") +
                              " is not supported; a perspective camera is used");
            }
            if (camera_.projection != Projection::kEquirectangular) {
                camera_.aperture_radius = float(p.number("lensradius", 0.0));
                camera_.focus_distance = float(p.number("focaldistance", 1e6));
                if (!(camera_.aperture_radius >= 0.0f && camera_.focus_distance > 0.0f))
                    throw InputError(source, line,
                                     "lensradius must not be negative, focaldistance positive");
            }
            camera_from_world_ = g.ctm;
            camera_fov_ = p.number("fov", 90.0);
            camera_seen_ = true;
            if (!(camera_fov_ > 0.0 && camera_fov_ < 180.0))
                throw InputError(source, line, "fov must be between 0 and 180");
        } else if (d == "Film") {
            width_ = whole_number(p, "xresolution", 1280, 1, 65536, source, line);
            height_ = whole_number(p, "yresolution", 720, 1, 65536, source, line);
            p.find("filename");
        } else if (d == "Sampler") {
            if (render_ && p.find("pixelsamples"))
                render_->value["spp"] =
                    whole_number(p, "pixelsamples", 16, 1, 1 << 20, source, line);
        } else if (d == "Integrator") {
            if (type != "path" && type != "volpath")
                warn_once(source, "Integrator \"" + type + "\" is rendered by glint's path tracer");
            if (render_) {
                render_->value["integrator"] = "path";
                if (p.find("maxdepth"))
                    render_->value["max_depth"] =
                        whole_number(p, "maxdepth", 5, 0, 1024, source, line);
            }
        } else if (d == "PixelFilter" || d == "ColorSpace" || d == "Option") {
            warn_once(source, d + " is not supported; glint's own is used");
            return;
        } else if (d == "MakeNamedMaterial") {
            const std::string name = type;
            named_materials_[name] = material(p.string("type", "diffuse"), p, source, name);
        } else if (d == "Material") {
            g.material = material(type, p, source, type);
        } else if (d == "NamedMaterial") {
            auto it = named_materials_.find(type);
            if (it == named_materials_.end())
                throw InputError(source, line, "no material named \"" + type + "\"");
            g.material = it->second;
        } else if (d == "AreaLightSource") {
            double l[3] = {1, 1, 1};
            if (!p.triple("L", l) && p.find("L"))
                warn_once(source, "AreaLightSource L that is not rgb is taken as white");
            const double scale = p.number("scale", 1.0);
            g.area_light = Color(float(l[0] * scale), float(l[1] * scale), float(l[2] * scale));
            g.two_sided_light = p.boolean("twosided", false);
        } else if (d == "LightSource") {
            light(type, p, source);
        } else if (d == "Shape") {
            shape(type, p, source, dir, line);
        } else {
            warn_once(source, "directive " + d + " is not supported; ignored");
            return;
        }
        warn_unused(source, d + " \"" + type + "\"", p);
    }

    int32_t material(const std::string& type, const PbrtParameters& p, const std::string& source,
                     const std::string& name) {
        Material m;
        m.name = name;
        double c[3];
        if (type == "diffuse") {
            m.set_base_color(p.triple("reflectance", c) ? Color(c[0], c[1], c[2]) : Color(0.5f));
        } else if (type == "coateddiffuse") {
            m.set_base_color(p.triple("reflectance", c) ? Color(c[0], c[1], c[2]) : Color(0.5f));
            m.metallic_roughness = true;
            m.metallic = 0.0f;
            m.roughness = glint_roughness(p);
            m.ior = float(p.number("interface.eta", p.number("eta", 1.5)));
        } else if (type == "conductor") {
            double eta[3] = {0.2, 0.92, 1.1}, k[3] = {3.9, 2.45, 2.14};  // pbrt's default: copper
            Color f0;
            if (p.triple("reflectance", c)) {
                f0 = Color(c[0], c[1], c[2]);
            } else {
                if (!p.triple("eta", eta) && p.find("eta"))
                    warn_once(source, "conductor eta as a named spectrum is taken as copper");
                if (!p.triple("k", k) && p.find("k"))
                    warn_once(source, "conductor k as a named spectrum is taken as copper");
                f0 = Color(conductor_f0(eta[0], k[0]), conductor_f0(eta[1], k[1]),
                           conductor_f0(eta[2], k[2]));
            }
            m.set_base_color(f0);
            m.metallic_roughness = true;
            m.metallic = 1.0f;
            m.roughness = glint_roughness(p);
        } else if (type == "dielectric" || type == "thindielectric") {
            m.set_base_color(Color(1.0f));
            m.transmission = 1.0f;
            m.ior = float(p.number("eta", 1.5));
            if (!(m.ior >= 1.0f && m.ior < 10.0f)) m.ior = 1.5f;
            const float roughness = glint_roughness(p);
            if (roughness > 0.0f) {
                m.metallic_roughness = true;
                m.metallic = 0.0f;
                m.roughness = roughness;
            }
        } else if (type == "interface") {
            m.set_base_color(Color(0.0f));  // scatters nothing; only its light (if any) shows
        } else {
            warn_once(source,
                      "material \"" + type + "\" is not supported; a grey diffuse one is used");
            m.set_base_color(Color(0.5f));
        }
        p.find("type");
        return scene_.add_material(m);
    }

    void light(const std::string& type, const PbrtParameters& p, const std::string& source) {
        double l[3] = {1, 1, 1};
        const double scale = p.number("scale", 1.0);
        if (type == "infinite") {
            if (p.find("filename")) {
                warn_once(source,
                          "LightSource \"infinite\" with a map is not supported (pbrt-v4 maps are "
                          "octahedral); use --env");
                return;
            }
            p.triple("L", l);
            scene_.background = Color(l[0] * scale, l[1] * scale, l[2] * scale);
            return;
        }
        Light light;
        if (type == "point") {
            p.triple("I", l);
            double from[3] = {0, 0, 0};
            p.triple("from", from);
            light.type = LightType::kPoint;
            light.position = Vec3(state_.ctm * glm::dvec4(from[0], from[1], from[2], 1.0));
            light.attenuation = Vec3(0, 0, 1);  // pbrt's inverse square law
        } else if (type == "distant") {
            p.triple("L", l);
            double from[3] = {0, 0, 0}, to[3] = {0, 0, 1};
            p.triple("from", from);
            p.triple("to", to);
            light.type = LightType::kDirectional;
            light.direction = glm::normalize(Vec3(
                state_.ctm * glm::dvec4(to[0] - from[0], to[1] - from[1], to[2] - from[2], 0.0)));
        } else {
            warn_once(source, "LightSource \"" + type + "\" is not supported; ignored");
            return;
        }
        // glint's light of intensity I has radiant intensity (or irradiance) π·I (DESIGN.md).
        light.color = Color(l[0], l[1], l[2]) * float(scale / kPi);
        light.intensity = 1.0f;
        scene_.lights.push_back(light);
    }

    void shape(const std::string& type, const PbrtParameters& p, const std::string& source,
               const std::string& dir, const std::string& line) {
        TriangleMesh mesh;
        if (type == "trianglemesh") {
            const PbrtParameter* positions = p.find("P");
            if (!positions || positions->numbers.size() % 3 != 0 || positions->numbers.empty())
                throw InputError(source, line,
                                 "trianglemesh needs \"point3 P\" (three numbers per point)");
            for (size_t i = 0; i + 2 < positions->numbers.size(); i += 3)
                mesh.positions.emplace_back(positions->numbers[i], positions->numbers[i + 1],
                                            positions->numbers[i + 2]);
            if (const PbrtParameter* n = p.find("N");
                n && n->numbers.size() == 3 * mesh.positions.size())
                for (size_t i = 0; i < n->numbers.size(); i += 3)
                    mesh.normals.emplace_back(n->numbers[i], n->numbers[i + 1], n->numbers[i + 2]);
            if (const PbrtParameter* uv = p.find("uv");
                uv && uv->numbers.size() == 2 * mesh.positions.size())
                for (size_t i = 0; i < uv->numbers.size(); i += 2)
                    mesh.uvs.emplace_back(uv->numbers[i], 1.0 - uv->numbers[i + 1]);  // v down
            const PbrtParameter* indices = p.find("indices");
            if (indices) {
                if (indices->numbers.size() % 3 != 0)
                    throw InputError(source, line, "indices must come in threes");
                for (double v : indices->numbers) {
                    if (!(v >= 0 && v < double(mesh.positions.size())) || v != std::floor(v))
                        throw InputError(source, line,
                                         "index " + std::to_string(v) + " is out of range");
                    mesh.indices.push_back(uint32_t(v));
                }
            } else if (mesh.positions.size() == 3) {
                mesh.indices = {0, 1, 2};
            } else {
                throw InputError(source, line, "trianglemesh needs \"integer indices\"");
            }
        } else if (type == "plymesh") {
            const std::string file = p.string("filename", "");
            if (file.empty()) throw InputError(source, line, "plymesh needs \"string filename\"");
            fs::path f(file);
            mesh = read_ply((f.is_absolute() ? f : fs::path(dir) / f).string(), diagnostics_);
        } else if (type == "sphere") {
            const double radius = p.number("radius", 1.0);
            if (!(radius > 0.0)) throw InputError(source, line, "sphere radius must be positive");
            if (state_.reverse_orientation)
                warn_once(source,
                          "ReverseOrientation on a sphere is not supported; it emits outwards");
            add_sphere(float(radius), source, line);
            return;
        } else {
            warn_once(source, "Shape \"" + type + "\" is not supported; skipped");
            return;
        }
        if (state_.reverse_orientation)
            for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
                std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
        add_mesh(std::move(mesh), source, line);
    }

    int32_t shape_material() {
        if (!state_.area_light) return state_.material;
        Material m = scene_.materials[size_t(state_.material)];
        m.emission = *state_.area_light;
        m.two_sided_emission = state_.two_sided_light;
        return scene_.add_material(m);
    }

    // The current transform, for a shape at `line`; a singular one places nothing.
    Transform placed(const std::string& source, const std::string& line) const {
        const Mat4 m(state_.ctm);
        if (!(std::fabs(glm::determinant(Mat3(m))) > 0.0f) || !is_finite(Vec3(m[3])))
            throw InputError(source, line, "the shape's transform is singular or not finite");
        return Transform::from_matrix(m);
    }

    void add_mesh(TriangleMesh mesh, const std::string& source, const std::string& line) {
        Instance inst;
        inst.name = mesh.name.empty() ? "pbrt shape" : mesh.name;
        inst.kind = ShapeKind::kMesh;
        inst.shape = uint32_t(scene_.meshes.size());
        inst.world_from_object = placed(source, line);
        inst.material = shape_material();
        scene_.meshes.push_back(std::move(mesh));
        scene_.instances.push_back(inst);
    }

    void add_sphere(float radius, const std::string& source, const std::string& line) {
        Instance inst;
        inst.name = "pbrt sphere";
        inst.kind = ShapeKind::kSphere;
        inst.shape = uint32_t(scene_.spheres.size());
        inst.world_from_object = placed(source, line);
        inst.material = shape_material();
        Sphere s;
        s.center = Vec3(0.0f);
        s.radius = radius;
        scene_.spheres.push_back(s);
        scene_.instances.push_back(inst);
    }

    Scene& scene_;
    Diagnostics& diagnostics_;
    RenderSection* render_;
    GraphicsState state_;
    std::vector<GraphicsState> stack_;
    std::map<std::string, int32_t> named_materials_;
    std::set<std::string> warned_;
    glm::dmat4 camera_from_world_{1.0};
    double camera_fov_ = 90.0;
    Camera camera_;  // its projection and lens; placed and given its field in finish()
    bool camera_seen_ = false;
    int width_ = 1280, height_ = 720;
};

}  // namespace

void load_pbrt(const std::string& path, Scene& scene, Diagnostics& diagnostics,
               RenderSection* render) {
    PbrtImporter importer(scene, diagnostics, render);
    if (render) render->value = nlohmann::json::object();
    importer.read_file_tokens(path, 0);
    importer.finish(path);
}

void load_pbrt_from_string(const std::string& text, const std::string& source,
                           const std::string& folder, Scene& scene, Diagnostics& diagnostics,
                           RenderSection* render) {
    PbrtImporter importer(scene, diagnostics, render);
    if (render) render->value = nlohmann::json::object();
    importer.read_tokens(text, source, folder, 0);
    importer.finish(source);
}

}  // namespace glint
