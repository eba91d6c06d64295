#include "io/obj_loader.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "io/bump_map.h"
#include "io/file_reader.h"
#include "io/image_io.h"
#include "io/obj_line_index.h"
#include "scene/mesh_tangents.h"
#include "scene/triangulate.h"

namespace glint {

namespace {

namespace fs = std::filesystem;

// Reads MTL files for tinyobjloader and remembers which keys each material set, because
// tinyobjloader reports an absent Ka, Pr or Pm as zero, while glint's defaults differ.
class MtlReader : public tinyobj::MaterialReader {
  public:
    explicit MtlReader(std::string base_dir) : base_dir_(std::move(base_dir)) {}

    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* material_map, std::string* warn,
                    std::string* err) override {
        std::string path = (fs::path(base_dir_) / name).string();
        std::string text;
        try {
            text = read_file(path);
        } catch (const InputError& e) {
            if (warn) *warn += std::string(e.what()) + "\n";
            (void)err;
            return false;
        }
        std::istringstream stream(text);
        tinyobj::LoadMtl(material_map, materials, &stream, warn, err);
        record_keys(text);
        return true;
    }

    bool has(const std::string& material, const std::string& key) const {
        auto it = keys_.find(material);
        return it != keys_.end() && it->second.count(key) > 0;
    }

  private:
    void record_keys(const std::string& text) {
        std::istringstream lines(text);
        std::string line, current;
        while (std::getline(lines, line)) {
            std::istringstream words(line);
            std::string key;
            words >> key;
            if (key == "newmtl") {
                std::getline(words >> std::ws, current);
                while (!current.empty() && (current.back() == '\r' || current.back() == ' '))
                    current.pop_back();
            } else if (!key.empty() && key[0] != '#') {
                keys_[current].insert(key);
            }
        }
    }

    std::string base_dir_;
    std::map<std::string, std::set<std::string>> keys_;
};

float max3(const tinyobj::real_t* c) { return std::max(c[0], std::max(c[1], c[2])); }
Color color3(const tinyobj::real_t* c) { return Color(c[0], c[1], c[2]); }

bool finite_color(const tinyobj::real_t* c) {
    return std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]);
}

// MTL's -o (origin offset) and -s (scale) of a map, u' = s·u + o in the file's coordinates,
// where v runs up the image; glint's v runs down it (v = 1 − v_file).
Mat3 uv_transform_of(const tinyobj::texture_option_t& option) {
    const float su = float(option.scale[0]), sv = float(option.scale[1]);
    const float ou = float(option.origin_offset[0]), ov = float(option.origin_offset[1]);
    Mat3 m(1.0f);
    m[0][0] = su;
    m[1][1] = sv;
    m[2] = Vec3(ou, 1.0f - sv - ov, 1.0f);
    return m;
}

// The maps an MTL material can name that glint does not read, by keyword.
std::vector<std::pair<const char*, const std::string*>> unread_maps(const tinyobj::material_t& m) {
    const std::pair<const char*, const std::string*> maps[] = {
        {"map_Ka", &m.ambient_texname},
        {"map_Ks", &m.specular_texname},
        {"map_Ns", &m.specular_highlight_texname},
        {"disp", &m.displacement_texname},
        {"map_d", &m.alpha_texname},
        {"refl", &m.reflection_texname},
        {"map_Pr", &m.roughness_texname},
        {"map_Pm", &m.metallic_texname},
        {"map_Ps", &m.sheen_texname}};
    std::vector<std::pair<const char*, const std::string*>> unread;
    for (const auto& map : maps)
        if (!map.second->empty()) unread.push_back(map);
    return unread;
}

// The maps an OBJ file's materials name, loaded into scene.textures once per file and use (a
// PNG that is both map_Kd and map_Ke is decoded once); a file that cannot be read leaves the
// map absent, warned for every material that names it.
class MapLoader {
  public:
    MapLoader(const std::string& base_dir, Scene& scene, Diagnostics& diagnostics,
              const std::string& source)
        : base_dir_(base_dir), scene_(scene), diagnostics_(diagnostics), source_(source) {}

    // `colour`: sRGB-encoded colour (decoded to linear), else data.
    TextureRef load(const std::string& file, const tinyobj::texture_option_t& option, bool colour,
                    const char* keyword, const std::string& material) {
        return load_as(file, option, colour ? Use::kColour : Use::kData, keyword, material);
    }
    // A height map, as the normal map of its slopes (normal_map_from_heights).
    TextureRef load_bump(const std::string& file, const tinyobj::texture_option_t& option,
                         const std::string& material) {
        return load_as(file, option, Use::kBump, "map_Bump", material);
    }

  private:
    enum class Use { kColour, kData, kBump };
    struct Key {
        std::string path;
        Use use;
        char channel;
        double strength;
        auto operator<=>(const Key&) const = default;
    };
    struct Loaded {
        int32_t texture = -1;
        std::string error;
    };

    TextureRef load_as(const std::string& file, const tinyobj::texture_option_t& option, Use use,
                       const char* keyword, const std::string& material) {
        TextureRef ref;
        if (file.empty()) return ref;
        const std::string path = (fs::path(base_dir_) / file).string();
        const Key key{path, use, use == Use::kBump ? option.imfchan : ' ',
                      use == Use::kBump ? option.bump_multiplier : 0.0};
        auto [it, fresh] = loaded_.try_emplace(key);
        Loaded& loaded = it->second;
        if (fresh) {
            try {
                Texture texture = read_texture(path, use == Use::kColour);
                if (use == Use::kBump)
                    texture = normal_map_from_heights(texture, option.imfchan,
                                                      float(option.bump_multiplier));
                scene_.textures.push_back(std::move(texture));
                loaded.texture = int32_t(scene_.textures.size() - 1);
            } catch (const InputError& e) {
                loaded.error = e.what();
            }
        }
        if (loaded.texture < 0) {
            diagnostics_.warn(source_ + ": material '" + material + "': " + keyword +
                              " not loaded, rendered without it (" + loaded.error + ")");
            return ref;
        }
        ref.texture = loaded.texture;
        ref.uv_transform = uv_transform_of(option);
        return ref;
    }

    const std::string& base_dir_;
    Scene& scene_;
    Diagnostics& diagnostics_;
    const std::string& source_;
    std::map<Key, Loaded> loaded_;
};

// Maps the material's lines name whose file tinyobjloader did not keep: it reads -o, -s and -t
// as three numbers, so `-s 0.1 0.2 file.png` takes the file name for the third.
void warn_maps_without_file(const tinyobj::material_t& m, const MtlReader& keys,
                            Diagnostics& diagnostics, const std::string& source) {
    struct Map {
        const char* keywords[3];  // its spellings, unused ones null
        const std::string* file;
    };
    const Map maps[] = {{{"map_Kd"}, &m.diffuse_texname},
                        {{"map_Ke"}, &m.emissive_texname},
                        {{"norm"}, &m.normal_texname},
                        {{"map_Ka"}, &m.ambient_texname},
                        {{"map_Ks"}, &m.specular_texname},
                        {{"map_Ns"}, &m.specular_highlight_texname},
                        {{"map_Bump", "map_bump", "bump"}, &m.bump_texname},
                        {{"disp"}, &m.displacement_texname},
                        {{"map_d"}, &m.alpha_texname},
                        {{"refl"}, &m.reflection_texname},
                        {{"map_Pr"}, &m.roughness_texname},
                        {{"map_Pm"}, &m.metallic_texname},
                        {{"map_Ps"}, &m.sheen_texname}};
    for (const Map& map : maps)
        for (const char* keyword : map.keywords)
            if (keyword && map.file->empty() && keys.has(m.name, keyword))
                diagnostics.warn(source + ": material '" + m.name + "': " + keyword +
                                 " names no file after its options, ignored");
}

Material convert_material(const tinyobj::material_t& m, const MtlReader& keys, MapLoader& maps,
                          Diagnostics& diagnostics, const std::string& source) {
    for (const tinyobj::real_t* c : {m.ambient, m.diffuse, m.specular, m.emission, m.transmittance})
        if (!finite_color(c))
            throw InputError(source, "material '" + m.name + "'", "colour is not a finite number");
    if (!std::isfinite(m.shininess) || !std::isfinite(m.ior) || !std::isfinite(m.dissolve))
        throw InputError(source, "material '" + m.name + "'", "Ns, Ni or d is not a finite number");

    Material out;
    out.name = m.name;
    out.set_base_color(glm::max(color3(m.diffuse), Color(0.0f)));
    if (keys.has(m.name, "Ka")) out.ambient = glm::max(color3(m.ambient), Color(0.0f));
    out.specular = glm::max(color3(m.specular), Color(0.0f));
    out.shininess = std::max(0.0f, float(m.shininess));
    out.emission = glm::max(color3(m.emission), Color(0.0f));
    out.ior = keys.has(m.name, "Ni") && m.ior >= 1.0f ? float(m.ior) : 1.5f;
    out.transmission = glm::clamp(1.0f - float(m.dissolve), 0.0f, 1.0f);
    if (keys.has(m.name, "Pr")) out.roughness = glm::clamp(float(m.roughness), 0.0f, 1.0f);
    if (keys.has(m.name, "Pm")) out.metallic = glm::clamp(float(m.metallic), 0.0f, 1.0f);
    out.metallic_roughness = keys.has(m.name, "Pr") || keys.has(m.name, "Pm");

    // tinyobjloader reports 0 for an MTL without `illum`; only a written illum selects a model,
    // else Kd, Ks and Ns decide, as illum 2 does.
    const int illum = keys.has(m.name, "illum") ? m.illum : 2;
    switch (illum) {
        case 0:
            out.unlit = true;
            break;  // colour on, no lighting
        case 1:
            out.specular = Color(0.0f);
            break;  // diffuse only
        case 3:
        case 5:
        case 8:  // mirror reflection
            out.reflectivity = glm::clamp(max3(m.specular), 0.0f, 1.0f);
            break;
        case 4:
        case 6:
        case 7:
        case 9:  // glass: reflection and refraction
            out.reflectivity = glm::clamp(max3(m.specular), 0.0f, 1.0f);
            if (illum != 4 && illum != 9)
                out.transmission =
                    std::max(out.transmission, glm::clamp(max3(m.transmittance), 0.0f, 1.0f));
            break;
        default:
            break;
    }

    warn_maps_without_file(m, keys, diagnostics, source);
    out.base_color_map = maps.load(m.diffuse_texname, m.diffuse_texopt, true, "map_Kd", m.name);
    out.emission_map = maps.load(m.emissive_texname, m.emissive_texopt, true, "map_Ke", m.name);
    for (const tinyobj::texture_option_t* option : {&m.normal_texopt, &m.bump_texopt})
        if (!std::isfinite(option->bump_multiplier))
            throw InputError(source, "material '" + m.name + "'", "-bm is not a finite number");
    // `norm`: a tangent-space normal map (OpenGL's +y up the image, as glTF's), -bm its scale.
    out.normal_map = maps.load(m.normal_texname, m.normal_texopt, false, "norm", m.name);
    out.normal_scale = float(m.normal_texopt.bump_multiplier);
    // `bump` (map_Bump): a height map, shaded as the normal map of its slopes (-bm scales them),
    // so that every integrator bumps alike. `norm`, where a material has both, is the finer.
    if (!m.bump_texname.empty() && out.normal_map.present()) {
        diagnostics.warn(source + ": material '" + m.name +
                         "': map_Bump ignored, its norm map is used");
    } else if (!m.bump_texname.empty()) {
        out.normal_map = maps.load_bump(m.bump_texname, m.bump_texopt, m.name);
        out.normal_scale = 1.0f;
    }
    return out;
}

// Gathers one OBJ shape into a triangle mesh with one vertex per distinct (v, vn, vt) tuple.
class MeshBuilder {
  public:
    MeshBuilder(const tinyobj::attrib_t& attrib, const ObjLineIndex& lines,
                const std::string& source)
        : attrib_(attrib), lines_(lines), source_(source) {}

    TriangleMesh build(const tinyobj::shape_t& shape, size_t& face_counter,
                       const std::vector<int32_t>& material_of) {
        TriangleMesh mesh;
        mesh.name = shape.name;
        vertex_ids_.clear();
        const auto& idx = shape.mesh.indices;
        bool any_normals = false, any_uvs = false;
        for (const auto& i : idx) {
            any_normals |= i.normal_index >= 0;
            any_uvs |= i.texcoord_index >= 0;
        }
        size_t offset = 0;
        for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f, ++face_counter) {
            size_t count = shape.mesh.num_face_vertices[f];
            std::vector<uint32_t> corner(count);
            std::vector<Vec3> positions(count);
            for (size_t k = 0; k < count; ++k) {
                const tinyobj::index_t& i = idx[offset + k];
                check_index(i.vertex_index, attrib_.vertices.size() / 3, "vertex", face_counter);
                if (i.normal_index >= 0)
                    check_index(i.normal_index, attrib_.normals.size() / 3, "normal", face_counter);
                if (i.texcoord_index >= 0)
                    check_index(i.texcoord_index, attrib_.texcoords.size() / 2,
                                "texture coordinate", face_counter);
                positions[k] = vec3_at(attrib_.vertices, i.vertex_index);
                corner[k] = vertex_for(i, mesh, any_normals, any_uvs);
            }
            Vec3 normal = polygon_normal(positions);
            // Corners without a normal take the face's own.
            if (any_normals)
                for (size_t k = 0; k < count; ++k)
                    if (idx[offset + k].normal_index < 0) mesh.normals[corner[k]] = normal;
            int32_t material = shape.mesh.material_ids[f];
            for (uint32_t local : triangulate_polygon(positions, normal))
                mesh.indices.push_back(corner[local]);
            for (size_t t = 0; t + 2 < count; ++t)
                mesh.face_materials.push_back(material >= 0 && size_t(material) < material_of.size()
                                                  ? material_of[size_t(material)]
                                                  : -1);
            offset += count;
        }
        return mesh;
    }

  private:
    static Vec3 vec3_at(const std::vector<tinyobj::real_t>& a, int i) {
        return Vec3(a[3 * size_t(i)], a[3 * size_t(i) + 1], a[3 * size_t(i) + 2]);
    }

    void check_index(int index, size_t count, const char* what, size_t face) const {
        if (index >= 0 && size_t(index) < count) return;
        throw InputError(source_, lines_.face_place(face),
                         std::string(what) + " index " + std::to_string(index + 1) +
                             " is out of range (the file has " + std::to_string(count) + ")");
    }

    uint32_t vertex_for(const tinyobj::index_t& i, TriangleMesh& mesh, bool normals, bool uvs) {
        auto key = std::make_tuple(i.vertex_index, i.normal_index, i.texcoord_index);
        auto [it, inserted] = vertex_ids_.try_emplace(key, uint32_t(mesh.positions.size()));
        if (!inserted) return it->second;
        mesh.positions.push_back(vec3_at(attrib_.vertices, i.vertex_index));
        if (normals)
            mesh.normals.push_back(i.normal_index >= 0 ? vec3_at(attrib_.normals, i.normal_index)
                                                       : Vec3(0.0f));
        if (uvs)
            mesh.uvs.push_back(
                i.texcoord_index >= 0
                    // OBJ's v points up the image; glint's (glTF's) points down.
                    ? Vec2(attrib_.texcoords[2 * size_t(i.texcoord_index)],
                           1.0f - attrib_.texcoords[2 * size_t(i.texcoord_index) + 1])
                    : Vec2(0.0f));
        return it->second;
    }

    const tinyobj::attrib_t& attrib_;
    const ObjLineIndex& lines_;
    const std::string& source_;
    std::map<std::tuple<int, int, int>, uint32_t> vertex_ids_;
};

}  // namespace

void load_obj_from_string(const std::string& text, const std::string& source,
                          const std::string& base_dir, const ImportOptions& options, Scene& scene,
                          Diagnostics& diagnostics) {
    ObjLineIndex lines(text, source);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream stream(text);
    MtlReader mtl(base_dir);
    bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, &mtl,
                               /*triangulate=*/false, /*default_vcols_fallback=*/false);
    if (!ok || !err.empty()) {
        while (!err.empty() && err.back() == '\n') err.pop_back();
        throw InputError(source, "", err.empty() ? "cannot parse OBJ" : err);
    }
    std::istringstream warnings(warn);
    for (std::string line; std::getline(warnings, line);)
        if (!line.empty()) diagnostics.warn(source + ": " + line);

    std::vector<int32_t> material_of;
    std::map<std::string, std::vector<std::string>> unread;  // keyword → materials naming it
    MapLoader maps(base_dir, scene, diagnostics, source);
    for (const auto& m : materials) {
        material_of.push_back(
            scene.add_material(convert_material(m, mtl, maps, diagnostics, source)));
        for (const auto& [keyword, file] : unread_maps(m)) unread[keyword].push_back(m.name);
    }
    for (const auto& [keyword, names] : unread)
        diagnostics.warn(source + ": " + keyword + " is not supported, ignored (material '" +
                         names[0] + "'" +
                         (names.size() > 1 ? " and " + std::to_string(names.size() - 1) + " more"
                                           : std::string()) +
                         ")");

    MeshBuilder builder(attrib, lines, source);
    size_t face_counter = 0;
    for (const auto& shape : shapes) {
        size_t corners = 0;
        for (unsigned char n : shape.mesh.num_face_vertices) corners += n;
        if (corners != shape.mesh.indices.size())
            throw InputError(source, "object '" + shape.name + "'",
                             "a face has more than 255 vertices, which the OBJ reader cannot hold");
        if (shape.mesh.num_face_vertices.empty()) continue;  // points and lines are not rendered
        TriangleMesh mesh = builder.build(shape, face_counter, material_of);
        // A normal map needs a tangent frame, which OBJ cannot give: one from the uvs.
        if (std::any_of(mesh.face_materials.begin(), mesh.face_materials.end(), [&](int32_t f) {
                return f >= 0 && scene.materials[size_t(f)].normal_map.present();
            }))
            compute_tangents(mesh, 0);
        Instance inst;
        inst.name = shape.name;
        inst.kind = ShapeKind::kMesh;
        inst.shape = uint32_t(scene.meshes.size());
        inst.world_from_object = options.world_from_file;
        inst.material = options.material_override >= 0 ? options.material_override : 0;
        inst.override_face_materials = options.material_override >= 0;
        scene.meshes.push_back(std::move(mesh));
        scene.instances.push_back(inst);
    }
    for (const auto& shape : shapes)
        if (!shape.lines.indices.empty() || !shape.points.indices.empty()) {
            diagnostics.warn(source + ": lines and points are not rendered; skipped");
            break;
        }
}

void load_obj(const std::string& path, const ImportOptions& options, Scene& scene,
              Diagnostics& diagnostics) {
    std::string text = read_file(path);
    std::string base = fs::path(path).parent_path().string();
    load_obj_from_string(text, path, base.empty() ? "." : base, options, scene, diagnostics);
}

}  // namespace glint
