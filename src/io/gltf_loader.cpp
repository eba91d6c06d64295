#include "io/gltf_loader.h"

#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "io/file_reader.h"
#include "io/glb_container.h"
#include "io/gltf_accessor.h"
#include "io/gltf_camera_light.h"
#include "io/gltf_instancing.h"
#include "io/gltf_json_check.h"
#include "io/gltf_material.h"
#include "io/gltf_validate.h"
#include "scene/mesh_tangents.h"

namespace glint {

namespace {

namespace fs = std::filesystem;

const std::set<std::string>& supported_extensions() {
    static const std::set<std::string> names = {"KHR_lights_punctual",
                                                "KHR_materials_unlit",
                                                "KHR_texture_transform",
                                                "KHR_mesh_quantization",
                                                "KHR_materials_emissive_strength",
                                                "KHR_materials_transmission",
                                                "KHR_materials_ior",
                                                "KHR_materials_clearcoat",
                                                "KHR_materials_sheen",
                                                "KHR_materials_specular",
                                                "KHR_materials_volume",
                                                "EXT_mesh_gpu_instancing"};
    return names;
}

// tinygltf would decode every image with stb; glint keeps the encoded bytes and decodes only
// the images it uses, reporting failures with the image's glTF path.
// An image in a buffer view is not copied: tinygltf passes its bytes before anything checked
// that the view lies inside its buffer (found by fuzzing), so glint reads it after validation.
bool keep_encoded_image(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
    if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// glint's own file access for tinygltf: only regular files are read (tinygltf's default opens a
// directory named by an empty URI and asks for 2^63 bytes), and paths are not shell-expanded.
bool regular_file_exists(const std::string& path, void*) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

std::string path_as_is(const std::string& path, void*) { return path; }

bool read_regular_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                       void*) {
    try {
        std::string bytes = read_file(path);
        out->assign(bytes.begin(), bytes.end());
        return true;
    } catch (const InputError& e) {
        if (err) *err += std::string(e.what()) + "\n";
        return false;
    }
}

bool refuse_to_write(std::string* err, const std::string&, const std::vector<unsigned char>&,
                     void*) {
    if (err) *err += "glint never writes glTF files\n";
    return false;
}

// tinygltf's error text for the cases check_gltf_json does not foresee, as one line: its lines
// joined, the same line once.
std::string one_line(const std::string& text) {
    std::string out, line;
    std::istringstream lines(text);
    while (std::getline(lines, line)) {
        while (!line.empty() && (line.back() == ' ' || line.back() == '.' || line.back() == '\r'))
            line.pop_back();
        if (line.empty() || out.find(line) != std::string::npos) continue;
        out += (out.empty() ? "" : "; ") + line;
    }
    return out.empty() ? "cannot parse glTF" : out;
}

class GltfImporter {
  public:
    GltfImporter(const tinygltf::Model& model, const std::string& source,
                 const ImportOptions& options, Scene& scene, Diagnostics& diagnostics)
        : m_(model),
          source_(source),
          options_(options),
          scene_(scene),
          diagnostics_(diagnostics),
          accessors_(model) {}

    void run() {
        check_extensions();
        warn_unsupported_content();
        GltfMaterialConverter materials(m_, source_, scene_,
                                        [this](const std::string& w) { warn_once(w); });
        for (size_t i = 0; i < m_.materials.size(); ++i)
            material_of_.push_back(materials.convert(i));
        // Every mesh is converted, placed or not, so that a bad one is reported either way.
        for (size_t i = 0; i < m_.meshes.size(); ++i) meshes_[int(i)] = convert_mesh(int(i));
        for (size_t i = 0; i < m_.cameras.size(); ++i)
            validate_gltf_camera(m_.cameras[i], source_, "cameras[" + std::to_string(i) + "]");
        for (size_t i = 0; i < m_.lights.size(); ++i)
            lights_.push_back(convert_gltf_light(
                m_.lights[i], source_,
                "extensions.KHR_lights_punctual.lights[" + std::to_string(i) + "]"));
        std::vector<int> roots = root_nodes();
        for (int root : roots) visit(root, glm::dmat4(options_.world_from_file.matrix));
    }

  private:
    [[noreturn]] void fail(const std::string& place, const std::string& what) const {
        throw InputError(source_, place, what);
    }
    void warn_once(const std::string& what) {
        if (warned_.insert(what).second) diagnostics_.warn(source_ + ": " + what);
    }

    void check_extensions() {
        for (const std::string& name : m_.extensionsRequired)
            if (!supported_extensions().count(name))
                fail("extensionsRequired",
                     "requires extension " + name + ", which glint does not support");
        for (const std::string& name : m_.extensionsUsed)
            if (!supported_extensions().count(name))
                warn_once("extension " + name + " is not supported; its content is ignored");
    }

    void warn_unsupported_content() {
        if (!m_.animations.empty())
            warn_once("animations are not supported; the file is shown unanimated");
        if (!m_.skins.empty())
            warn_once("skins are not supported; meshes are shown in their bind pose");
        for (const auto& mesh : m_.meshes)
            for (const auto& prim : mesh.primitives)
                if (!prim.targets.empty()) {
                    warn_once("morph targets are not supported; meshes are shown without them");
                    return;
                }
    }

    std::vector<int> root_nodes() const {
        int scene = m_.defaultScene >= 0 ? m_.defaultScene : (m_.scenes.empty() ? -1 : 0);
        if (scene >= 0) return m_.scenes[size_t(scene)].nodes;
        // No scene at all: show every node that has no parent.
        std::vector<bool> is_child(m_.nodes.size(), false);
        for (const auto& n : m_.nodes)
            for (int c : n.children) is_child[size_t(c)] = true;
        std::vector<int> roots;
        for (size_t i = 0; i < m_.nodes.size(); ++i)
            if (!is_child[i]) roots.push_back(int(i));
        return roots;
    }

    static glm::dmat4 local_transform(const tinygltf::Node& n) {
        if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());
        glm::dmat4 t(1.0), r(1.0), s(1.0);
        if (n.translation.size() == 3)
            t = glm::translate(glm::dmat4(1.0), glm::make_vec3(n.translation.data()));
        if (n.rotation.size() == 4) {
            glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
            double len = glm::length(q);
            if (len > 0.0) r = glm::mat4_cast(q / len);
        }
        if (n.scale.size() == 3) s = glm::scale(glm::dmat4(1.0), glm::make_vec3(n.scale.data()));
        return t * r * s;
    }

    void visit(int index, const glm::dmat4& parent) {
        const tinygltf::Node& node = m_.nodes[size_t(index)];
        std::string place = "nodes[" + std::to_string(index) + "]";
        glm::dmat4 world = parent * local_transform(node);
        auto instancing = node.extensions.find("EXT_mesh_gpu_instancing");
        if (node.mesh >= 0 && instancing != node.extensions.end()) {
            // The node's mesh drawn once per instance, each placed within the node.
            for (const glm::dmat4& local :
                 gltf_instance_transforms(m_, accessors_, instancing->second, source_,
                                          place + ".extensions.EXT_mesh_gpu_instancing"))
                add_mesh_instances(node.mesh, world * local, node.name);
        } else if (node.mesh >= 0) {
            add_mesh_instances(node.mesh, world, node.name);
        }
        if (node.camera >= 0) add_camera(node.camera, world);
        auto light = node.extensions.find("KHR_lights_punctual");
        if (light != node.extensions.end()) add_light(light->second, world, place);
        for (int child : node.children) visit(child, world);
    }

    void add_mesh_instances(int mesh_index, const glm::dmat4& world, const std::string& node_name) {
        auto it = meshes_.find(mesh_index);
        Mat4 m(world);
        if (std::fabs(glm::determinant(Mat3(m))) < 1e-30f ||
            !std::isfinite(glm::determinant(Mat3(m)))) {
            warn_once("a node with a singular transform is skipped");
            return;
        }
        for (const auto& [mesh, material] : it->second) {
            Instance inst;
            inst.name = node_name.empty() ? m_.meshes[size_t(mesh_index)].name : node_name;
            inst.kind = ShapeKind::kMesh;
            inst.shape = mesh;
            inst.world_from_object = Transform::from_matrix(m);
            bool overridden = options_.material_override >= 0;
            inst.material = overridden ? options_.material_override : material;
            inst.override_face_materials = overridden;
            scene_.instances.push_back(inst);
        }
    }

    // One TriangleMesh per triangle primitive, with the scene material it uses.
    std::vector<std::pair<uint32_t, int32_t>> convert_mesh(int mesh_index) {
        std::vector<std::pair<uint32_t, int32_t>> out;
        const tinygltf::Mesh& mesh = m_.meshes[size_t(mesh_index)];
        for (size_t k = 0; k < mesh.primitives.size(); ++k) {
            std::string place =
                "meshes[" + std::to_string(mesh_index) + "].primitives[" + std::to_string(k) + "]";
            TriangleMesh tri;
            tri.name = mesh.name;
            if (!convert_primitive(mesh.primitives[k], place, tri)) continue;
            int material = mesh.primitives[k].material;
            int32_t scene_material =
                material >= 0 ? material_of_[size_t(material)] : default_material();
            scene_.meshes.push_back(std::move(tri));
            out.emplace_back(uint32_t(scene_.meshes.size() - 1), scene_material);
        }
        return out;
    }

    // glTF's default material is single-sided white, unlike glint's own default.
    int32_t default_material() {
        if (default_material_ < 0) {
            Material m;
            m.name = "glTF default";
            m.set_base_color(Color(1.0f));
            m.one_sided = true;
            default_material_ = scene_.add_material(m);
        }
        return default_material_;
    }

    const tinygltf::Accessor& attribute(const tinygltf::Primitive& prim, const char* name,
                                        int& index) const {
        index = prim.attributes.at(name);
        return m_.accessors[size_t(index)];
    }

    bool quantized() const {
        for (const auto& e : m_.extensionsUsed)
            if (e == "KHR_mesh_quantization") return true;
        return false;
    }

    void check_attribute_format(const tinygltf::Accessor& a, const std::string& place, int type,
                                bool allow_normalized_unsigned, bool allow_quantized) const {
        if (a.type != type) fail(place, "has the wrong accessor type");
        bool is_float = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
        bool unsigned_normalized =
            a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                             a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
        bool quantized_ok = allow_quantized && quantized() &&
                            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        if (!is_float && !(allow_normalized_unsigned && unsigned_normalized) && !quantized_ok)
            fail(place, "has an invalid component type for this attribute");
        if (a.bufferView >= 0) {
            const auto& view = m_.bufferViews[size_t(a.bufferView)];
            if ((view.byteOffset + a.byteOffset) % 4 != 0 || view.byteStride % 4 != 0)
                fail(place, "vertex attribute data must be aligned to 4 bytes");
        }
    }

    bool convert_primitive(const tinygltf::Primitive& prim, const std::string& place,
                           TriangleMesh& tri) {
        if (prim.mode <= TINYGLTF_MODE_LINE_STRIP) {
            warn_once("points and lines are not rendered; skipped");
            return false;
        }
        if (!prim.attributes.count("POSITION")) {
            warn_once("a primitive without POSITION is skipped");
            return false;
        }
        std::map<int, int> views_used;  // buffer view → attribute accessors using it
        int index;
        const auto& pos = attribute(prim, "POSITION", index);
        check_attribute_format(pos, place + ".attributes.POSITION", TINYGLTF_TYPE_VEC3, false,
                               true);
        std::vector<float> p =
            accessors_.read_floats(index, source_, "accessors[" + std::to_string(index) + "]");
        const size_t count = pos.count;
        for (size_t i = 0; i < count; ++i)
            tri.positions.emplace_back(p[3 * i], p[3 * i + 1], p[3 * i + 2]);

        for (const auto& [name, accessor] : prim.attributes) {
            const auto& a = m_.accessors[size_t(accessor)];
            if (a.count != count)
                fail(place + ".attributes." + name, "has a different count than POSITION");
            if (a.bufferView >= 0) ++views_used[a.bufferView];
        }
        for (const auto& [view, users] : views_used)
            if (users > 1 && m_.bufferViews[size_t(view)].byteStride == 0)
                fail(place, "attributes share bufferViews[" + std::to_string(view) +
                                "], which has no byteStride");

        if (prim.attributes.count("NORMAL")) {
            const auto& a = attribute(prim, "NORMAL", index);
            check_attribute_format(a, place + ".attributes.NORMAL", TINYGLTF_TYPE_VEC3, false,
                                   true);
            std::vector<float> n =
                accessors_.read_floats(index, source_, "accessors[" + std::to_string(index) + "]");
            for (size_t i = 0; i < count; ++i)
                tri.normals.emplace_back(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
        }
        check_material_texcoords(prim, place);
        auto read_attribute = [&](const char* name, int type, bool normalized_ok) {
            const auto& a = attribute(prim, name, index);
            check_attribute_format(a, place + ".attributes." + name, type, normalized_ok, true);
            return accessors_.read_floats(index, source_,
                                          "accessors[" + std::to_string(index) + "]");
        };
        for (int set = 0; set < 2; ++set) {
            const std::string name = "TEXCOORD_" + std::to_string(set);
            if (!prim.attributes.count(name)) continue;
            std::vector<float> uv = read_attribute(name.c_str(), TINYGLTF_TYPE_VEC2, true);
            std::vector<Vec2>& out = set == 0 ? tri.uvs : tri.uvs1;
            for (size_t i = 0; i < count; ++i) out.emplace_back(uv[2 * i], uv[2 * i + 1]);
        }
        if (prim.attributes.count("COLOR_0")) {
            const int type = m_.accessors[size_t(prim.attributes.at("COLOR_0"))].type;
            const int n = type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
            std::vector<float> c =
                read_attribute("COLOR_0", n == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4, true);
            for (size_t i = 0; i < count; ++i)
                tri.colors.emplace_back(c[n * i], c[n * i + 1], c[n * i + 2],
                                        n == 4 ? c[n * i + 3] : 1.0f);
        }
        if (prim.attributes.count("TANGENT")) {
            std::vector<float> t = read_attribute("TANGENT", TINYGLTF_TYPE_VEC4, false);
            for (size_t i = 0; i < count; ++i)
                tri.tangents.emplace_back(t[4 * i], t[4 * i + 1], t[4 * i + 2],
                                          t[4 * i + 3] < 0.0f ? -1.0f : 1.0f);
        }
        std::vector<uint32_t> indices = read_indices(prim, place, count);
        assemble_triangles(prim.mode, indices, tri.indices);
        // A normal map needs a tangent frame; a file that gives none gets one from its uvs.
        if (prim.material >= 0 && tri.tangents.empty() &&
            m_.materials[size_t(prim.material)].normalTexture.index >= 0)
            compute_tangents(tri, m_.materials[size_t(prim.material)].normalTexture.texCoord);
        return !tri.indices.empty();
    }

    // Every texture of the primitive's material reads a set of texture coordinates the
    // primitive has (sets beyond 1 are ignored with a warning by the material converter).
    void check_material_texcoords(const tinygltf::Primitive& prim, const std::string& place) const {
        if (prim.material < 0) return;
        const tinygltf::Material& g = m_.materials[size_t(prim.material)];
        const std::pair<const char*, int> textures[] = {
            {"base colour", g.pbrMetallicRoughness.baseColorTexture.index >= 0
                                ? gltf_texcoord_of(g.pbrMetallicRoughness.baseColorTexture)
                                : -1},
            {"metallic-roughness",
             g.pbrMetallicRoughness.metallicRoughnessTexture.index >= 0
                 ? gltf_texcoord_of(g.pbrMetallicRoughness.metallicRoughnessTexture)
                 : -1},
            {"emissive", g.emissiveTexture.index >= 0 ? gltf_texcoord_of(g.emissiveTexture) : -1},
            {"normal", g.normalTexture.index >= 0 ? g.normalTexture.texCoord : -1},
            {"occlusion", g.occlusionTexture.index >= 0 ? g.occlusionTexture.texCoord : -1}};
        for (const auto& [name, set] : textures) {
            if (set < 0 || set > 1) continue;
            const std::string uv_name = "TEXCOORD_" + std::to_string(set);
            if (!prim.attributes.count(uv_name))
                fail(place, std::string("its material's ") + name + " texture reads " + uv_name +
                                ", which the primitive lacks");
        }
    }

    std::vector<uint32_t> read_indices(const tinygltf::Primitive& prim, const std::string& place,
                                       size_t count) const {
        std::vector<uint32_t> indices;
        if (prim.indices < 0) {
            for (size_t i = 0; i < count; ++i) indices.push_back(uint32_t(i));
            return indices;
        }
        const auto& a = m_.accessors[size_t(prim.indices)];
        std::string ip = place + ".indices";
        if (a.type != TINYGLTF_TYPE_SCALAR || a.normalized ||
            (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
             a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
             a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
            fail(ip, "indices must be unsigned byte, short or int scalars");
        if (a.bufferView < 0 || a.sparse.isSparse)
            fail(ip, "sparse or buffer-less indices are not supported");
        if (m_.bufferViews[size_t(a.bufferView)].byteStride != 0)
            fail(ip, "index data must not have a byteStride");
        indices = accessors_.read_indices(prim.indices);
        uint32_t restart = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 0xFFu
                           : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                               ? 0xFFFFu
                               : 0xFFFFFFFFu;
        for (size_t i = 0; i < indices.size(); ++i) {
            if (indices[i] == restart)
                fail(ip, "index " + std::to_string(i) + " is the primitive restart value");
            if (indices[i] >= count)
                fail(ip, "index " + std::to_string(i) + " is " + std::to_string(indices[i]) +
                             ", but there are only " + std::to_string(count) + " vertices");
        }
        return indices;
    }

    static void assemble_triangles(int mode, const std::vector<uint32_t>& v,
                                   std::vector<uint32_t>& out) {
        auto emit = [&](uint32_t a, uint32_t b, uint32_t c) { out.insert(out.end(), {a, b, c}); };
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            for (size_t i = 0; i + 2 < v.size(); i += 3) emit(v[i], v[i + 1], v[i + 2]);
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            // Every other triangle swaps its first two corners to keep the winding.
            for (size_t i = 0; i + 2 < v.size(); ++i)
                i % 2 == 0 ? emit(v[i], v[i + 1], v[i + 2]) : emit(v[i + 1], v[i], v[i + 2]);
        } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
            for (size_t i = 1; i + 1 < v.size(); ++i) emit(v[0], v[i], v[i + 1]);
        }
    }

    void add_camera(int index, const glm::dmat4& world) {
        const tinygltf::Camera& c = m_.cameras[size_t(index)];
        std::string place = "cameras[" + std::to_string(index) + "]";
        if (!options_.import_camera || scene_.has_camera) return;
        Camera camera = gltf_camera(c, world);
        if (!is_finite(Vec3(camera.world_from_view[0])) ||
            !is_finite(Vec3(camera.world_from_view[1]))) {
            warn_once(place + ": camera node transform is degenerate; camera ignored");
            return;
        }
        scene_.camera = camera;
        scene_.has_camera = true;
    }

    void add_light(const tinygltf::Value& ext, const glm::dmat4& world,
                   const std::string& node_place) {
        std::string place = node_place + ".extensions.KHR_lights_punctual.light";
        if (!ext.IsObject() || !ext.Has("light") ||
            !(ext.Get("light").IsInt() || ext.Get("light").IsNumber()))
            fail(place, "must be a light index");
        int index = ext.Get("light").GetNumberAsInt();
        if (index < 0 || size_t(index) >= m_.lights.size())
            fail(place, "refers to light " + std::to_string(index) + ", which does not exist");
        Light light = lights_[size_t(index)];
        light.position = Vec3(world[3]);
        light.direction = glm::normalize(Vec3(world * glm::dvec4(0, 0, -1, 0)));
        if (!is_finite(light.position) || !is_finite(light.direction)) {
            warn_once(place + ": light node transform is degenerate; light ignored");
            return;
        }
        scene_.lights.push_back(light);
    }

    const tinygltf::Model& m_;
    const std::string& source_;
    const ImportOptions& options_;
    Scene& scene_;
    Diagnostics& diagnostics_;
    GltfAccessorReader accessors_;
    std::vector<int32_t> material_of_;
    int32_t default_material_ = -1;
    std::map<int, std::vector<std::pair<uint32_t, int32_t>>> meshes_;
    std::vector<Light> lights_;
    std::set<std::string> warned_;
};

}  // namespace

void load_gltf_from_memory(const uint8_t* data, size_t size, const std::string& source,
                           const std::string& base_dir, const ImportOptions& options, Scene& scene,
                           Diagnostics& diagnostics) {
    if (size > std::numeric_limits<unsigned int>::max())
        throw InputError(source, "", "file is too large");
    tinygltf::TinyGLTF parser;
    parser.SetImageLoader(keep_encoded_image, nullptr);
    parser.SetFsCallbacks(
        {regular_file_exists, path_as_is, read_regular_file, refuse_to_write, nullptr});
    tinygltf::Model model;
    std::string err, warn;
    bool ok;
    if (has_glb_magic(data, size)) {
        validate_glb_container(data, size, source);
        const GlbChunks chunks = glb_chunks(data, size);
        check_gltf_json(chunks.json, source, true, chunks.bin_length, base_dir);
    } else if (size >= 3 && std::memcmp(data, "\xEF\xBB\xBF", 3) == 0) {
        throw InputError(source, "1:1", "glTF JSON must not start with a byte order mark");
    } else {
        check_gltf_json(std::string_view(reinterpret_cast<const char*>(data), size), source, false,
                        -1, base_dir);
    }
    try {
        if (has_glb_magic(data, size)) {
            ok = parser.LoadBinaryFromMemory(&model, &err, &warn, data, unsigned(size), base_dir);
        } else {
            std::string text(reinterpret_cast<const char*>(data), size);
            ok = parser.LoadASCIIFromString(&model, &err, &warn, text.c_str(),
                                            unsigned(text.size()), base_dir);
        }
    } catch (const std::exception& e) {
        // tinygltf throws (bad_alloc, nlohmann's errors) on some malformed input.
        throw InputError(source, "", std::string("malformed glTF: ") + e.what());
    }
    if (!ok) throw InputError(source, "", one_line(err.empty() ? "cannot parse glTF" : err));
    std::istringstream warnings(warn);
    for (std::string line; std::getline(warnings, line);)
        if (!line.empty()) diagnostics.warn(source + ": " + line);
    if (model.asset.version.empty() || model.asset.version[0] != '2')
        throw InputError(source, "asset.version",
                         "glint reads glTF 2.x, this file says '" + model.asset.version + "'");
    validate_gltf_document(model, source);
    GltfImporter(model, source, options, scene, diagnostics).run();
}

void load_gltf(const std::string& path, const ImportOptions& options, Scene& scene,
               Diagnostics& diagnostics) {
    std::string bytes = read_file(path);
    std::string base = fs::path(path).parent_path().string();
    load_gltf_from_memory(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), path,
                          base.empty() ? "." : base, options, scene, diagnostics);
}

}  // namespace glint
