#include "io/gltf_json_check.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cctype>
#include <filesystem>
#include <initializer_list>
#include <system_error>

#include "core/error.h"
#include "io/json_value.h"

namespace glint {

namespace {

using Json = nlohmann::json;

const char* const kTopLevelArrays[] = {
    "accessors", "animations", "buffers",  "bufferViews", "cameras", "images",  "materials",
    "meshes",    "nodes",      "samplers", "scenes",      "skins",   "textures"};

class GltfJsonCheck {
  public:
    GltfJsonCheck(const Json& doc, const std::string& source, bool binary, long long bin_chunk,
                  const std::string& base_dir)
        : doc_(doc), source_(source), binary_(binary), bin_chunk_(bin_chunk), base_dir_(base_dir) {}

    void run() {
        if (!doc_.is_object()) fail("", "a glTF document must be a JSON object");
        if (!doc_.contains("asset") || !doc_["asset"].is_object())
            fail("asset", "missing, or not an object");
        if (const Json* version = member(doc_["asset"], "version");
            !version || !version->is_string())
            fail("asset.version", "missing, or not a string");
        for (const char* name : kTopLevelArrays) {
            if (!doc_.contains(name)) continue;
            if (!doc_[name].is_array()) fail(name, "expected an array");
            for (size_t i = 0; i < doc_[name].size(); ++i)
                if (!doc_[name][i].is_object()) fail(path(name, i), "expected an object");
        }
        for (size_t i = 0; i < count("buffers"); ++i) check_buffer(i);
        for (size_t i = 0; i < count("bufferViews"); ++i) {
            const Json& view = doc_["bufferViews"][i];
            const std::string at = path("bufferViews", i);
            if (!member(view, "buffer")) fail(at + ".buffer", "missing");
            reference(view, "buffer", "buffers", at);
            positive_integer(view, "byteLength", at);
            if (const Json* stride = member(view, "byteStride")) {
                const int64_t s = stride->is_number_integer() ? stride->get<int64_t>() : -1;
                if (s < 4 || s > 252 || s % 4 != 0)
                    fail(at + ".byteStride",
                         "'" + shown(*stride) + "' is not a multiple of 4 in 4..252");
            }
        }
        for (size_t i = 0; i < count("cameras"); ++i)
            required(doc_["cameras"][i], "type", path("cameras", i));
        for (size_t a = 0; a < count("animations"); ++a) {
            const Json& animation = doc_["animations"][a];
            const std::string at = path("animations", a);
            for (const char* list : {"channels", "samplers"}) {
                const Json* entries = member(animation, list);
                if (!entries || !entries->is_array()) fail(at + "." + list, "missing");
                for (size_t k = 0; k < entries->size(); ++k) {
                    const std::string entry = at + "." + list + "[" + std::to_string(k) + "]";
                    if (!(*entries)[k].is_object()) fail(entry, "expected an object");
                    const std::array<const char*, 2> keys = std::string(list) == "channels"
                                                                ? std::array{"sampler", "target"}
                                                                : std::array{"input", "output"};
                    for (const char* key : keys) required((*entries)[k], key, entry);
                }
            }
        }
        for (size_t i = 0; i < count("accessors"); ++i) {
            const Json& a = doc_["accessors"][i];
            const std::string at = path("accessors", i);
            const Json* type = member(a, "type");
            static const char* const kTypes[] = {"SCALAR", "VEC2", "VEC3", "VEC4",
                                                 "MAT2",   "MAT3", "MAT4"};
            bool known = false;
            for (const char* t : kTypes) known = known || (type && type->is_string() && *type == t);
            if (!known)
                fail(at + ".type", (type ? "'" + shown(*type) + "'" : std::string("missing")) +
                                       " is not one of SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3, MAT4");
            reference(a, "bufferView", "bufferViews", at);
            component_type(a, at, false);
            count_of(a, at);
            if (const Json* sparse = member(a, "sparse"); sparse && sparse->is_object()) {
                count_of(*sparse, at + ".sparse");
                for (const char* part : {"indices", "values"}) {
                    const std::string where = at + ".sparse." + part;
                    const Json* p = member(*sparse, part);
                    if (!p || !p->is_object()) fail(where, "missing, or not an object");
                    required(*p, "bufferView", where);
                    reference(*p, "bufferView", "bufferViews", where);
                    if (std::string(part) == "indices") component_type(*p, where, true);
                }
            }
        }
        for (size_t i = 0; i < count("materials"); ++i) check_material_factors(i);
        for (size_t i = 0; i < count("images"); ++i) {
            const Json& image = doc_["images"][i];
            const std::string at = path("images", i);
            reference(image, "bufferView", "bufferViews", at);
            const Json* uri = member(image, "uri");
            if (!uri && !member(image, "bufferView")) fail(at, "needs a bufferView or a uri");
            if (uri && uri->is_string() && uri->get<std::string>().rfind("data:", 0) == 0 &&
                !decodable_data_uri(uri->get<std::string>(), {"image/png", "image/jpeg"}))
                fail(at + ".uri", "'" + shown(*uri) + "' is not a base64 PNG or JPEG data URI");
        }
        for (size_t m = 0; m < count("meshes"); ++m) {
            const Json* primitives = member(doc_["meshes"][m], "primitives");
            if (!primitives || !primitives->is_array()) continue;  // validate_gltf_document's
            for (size_t p = 0; p < primitives->size(); ++p) {
                const Json& primitive = (*primitives)[p];
                const std::string at = path("meshes", m) + ".primitives[" + std::to_string(p) + "]";
                if (!primitive.is_object()) fail(at, "expected an object");
                reference(primitive, "indices", "accessors", at);
                if (const Json* indices = member(primitive, "indices");
                    indices && !member(doc_["accessors"][indices->get<size_t>()], "bufferView"))
                    fail(at + ".indices", "accessor " + shown(*indices) +
                                              " has no bufferView: indices that are all zero "
                                              "are not supported");
                if (const Json* attributes = member(primitive, "attributes");
                    attributes && attributes->is_object())
                    for (const auto& [name, value] : attributes->items())
                        reference_value(value, "accessors", at + ".attributes." + name);
            }
        }
        for (size_t i = 0; i < count("skins"); ++i) {
            const Json* joints = member(doc_["skins"][i], "joints");
            if (!joints || !joints->is_array()) fail(path("skins", i) + ".joints", "missing");
        }
        check_punctual_lights();
    }

  private:
    void check_punctual_lights() const {
        const Json* extensions = member(doc_, "extensions");
        const Json* punctual = extensions && extensions->is_object()
                                   ? member(*extensions, "KHR_lights_punctual")
                                   : nullptr;
        const Json* lights =
            punctual && punctual->is_object() ? member(*punctual, "lights") : nullptr;
        if (!lights || !lights->is_array()) return;
        for (size_t i = 0; i < lights->size(); ++i) {
            const Json& light = (*lights)[i];
            const std::string at =
                "extensions.KHR_lights_punctual.lights[" + std::to_string(i) + "]";
            if (!light.is_object()) fail(at, "expected an object");
            const Json* type = member(light, "type");
            if (!type) fail(at + ".type", "missing");
            if (*type == "spot" && !member(light, "spot"))
                fail(at + ".spot", "missing (a spot light needs its cone angles)");
        }
    }

    // tinygltf refuses factors of the wrong length; glint says where they are.
    void check_material_factors(size_t i) const {
        const Json& material = doc_["materials"][i];
        const std::string at = path("materials", i);
        numbers(material, "emissiveFactor", 3, at);
        if (const Json* pbr = member(material, "pbrMetallicRoughness"); pbr && pbr->is_object())
            numbers(*pbr, "baseColorFactor", 4, at + ".pbrMetallicRoughness");
    }

    void numbers(const Json& object, const char* key, size_t n, const std::string& at) const {
        const Json* value = member(object, key);
        if (!value) return;
        bool ok = value->is_array() && value->size() == n;
        for (size_t k = 0; ok && k < n; ++k) ok = (*value)[k].is_number();
        if (!ok)
            fail(at + "." + key,
                 "'" + shown(*value) + "' is not an array of " + std::to_string(n) + " numbers");
    }

    void positive_integer(const Json& object, const char* key, const std::string& at) const {
        const Json* value = member(object, key);
        if (!value || !value->is_number_integer() || value->get<int64_t>() < 1)
            fail(at + "." + key, "missing, or not a positive integer");
    }

    void count_of(const Json& object, const std::string& at) const {
        const Json* value = member(object, "count");
        if (!value || !value->is_number_integer() || value->get<int64_t>() < 0)
            fail(at + ".count", "missing, or not a count");
    }

    // 5120..5126 but 5124 (signed 32-bit is not in glTF); index types are unsigned.
    void component_type(const Json& object, const std::string& at, bool index) const {
        const Json* value = member(object, "componentType");
        const int64_t t = value && value->is_number_integer() ? value->get<int64_t>() : int64_t(-1);
        const bool valid =
            index ? t == 5121 || t == 5123 || t == 5125 : t >= 5120 && t <= 5126 && t != 5124;
        if (!valid)
            fail(at + ".componentType",
                 (value ? "'" + shown(*value) + "'" : std::string("missing")) +
                     (index ? " is not an unsigned integer type (5121, 5123, 5125)"
                            : " is not a glTF component type (5120-5123, 5125, 5126)"));
    }

    void check_buffer(size_t i) const {
        const Json& buffer = doc_["buffers"][i];
        const std::string at = path("buffers", i);
        const Json* length = member(buffer, "byteLength");
        if (!length || !length->is_number_integer() || length->get<int64_t>() < 1)
            fail(at + ".byteLength", "missing, or not a positive integer");
        const int64_t bytes = length->get<int64_t>();
        const Json* uri = member(buffer, "uri");
        if (!uri) {
            if (!(binary_ && i == 0))
                fail(at + ".uri", "missing (only a GLB file's first buffer may leave it out)");
            if (bin_chunk_ < 0) fail(at, "has no uri, and the GLB file has no BIN chunk");
            if (bytes > bin_chunk_)
                fail(at + ".byteLength",
                     std::to_string(bytes) + ", the BIN chunk holds " + std::to_string(bin_chunk_));
            return;
        }
        if (!uri->is_string()) fail(at + ".uri", "expected a string");
        const std::string text = uri->get<std::string>();
        if (text.rfind("data:", 0) == 0) {
            if (!decodable_data_uri(text, {"application/octet-stream", "application/gltf-buffer"},
                                    size_t(bytes)))
                fail(at + ".uri", "'" + shown(*uri) + "' is not a base64 data URI of " +
                                      std::to_string(bytes) +
                                      " bytes or more (application/octet-stream or "
                                      "application/gltf-buffer)");
            return;
        }
        if (text.find(':') != std::string::npos && text.find(':') < text.find('/'))
            fail(at + ".uri", "'" + shown(*uri) +
                                  "' is neither a relative path nor a data URI (glint reads no "
                                  "network)");
        std::error_code error;
        const std::filesystem::path file = std::filesystem::path(base_dir_) / text;
        if (!std::filesystem::exists(file, error))
            fail(at + ".uri", "no file '" + shown(*uri) + "' beside the glTF");
    }

    // "data:MIME;base64,…" with one of `mimes` and valid base64 of at least `bytes` bytes.
    static bool decodable_data_uri(const std::string& uri, std::initializer_list<const char*> mimes,
                                   size_t bytes = 0) {
        const size_t comma = uri.find(',');
        if (comma == std::string::npos) return false;
        const std::string head = uri.substr(5, comma - 5);
        bool known = false;
        for (const char* mime : mimes) known = known || head == std::string(mime) + ";base64";
        if (!known) return false;
        size_t digits = 0, padding = 0;
        for (size_t k = comma + 1; k < uri.size(); ++k) {
            const char c = uri[k];
            if (c == '=') {
                ++padding;
                continue;
            }
            if (padding > 0 ||
                !(std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/'))
                return false;
            ++digits;
        }
        if ((digits + padding) % 4 != 0 || padding > 2) return false;
        return digits * 6 / 8 >= bytes;
    }

    void required(const Json& object, const char* key, const std::string& at) const {
        if (!member(object, key)) fail(at + "." + key, "missing");
    }

    [[noreturn]] void fail(const std::string& place, const std::string& what) const {
        throw InputError(source_, place, what);
    }
    static std::string path(const char* array, size_t i) {
        return std::string(array) + "[" + std::to_string(i) + "]";
    }
    size_t count(const char* array) const { return doc_.contains(array) ? doc_[array].size() : 0; }
    static const Json* member(const Json& object, const char* key) {
        auto it = object.find(key);
        return it == object.end() ? nullptr : &*it;
    }
    // A value as a message shows it: its JSON, cut to 40 characters.
    static std::string shown(const Json& value) {
        std::string text = value.is_string() ? value.get<std::string>() : value.dump();
        return text.size() > 40 ? text.substr(0, 40) + "…" : text;
    }
    void reference(const Json& object, const char* key, const char* array,
                   const std::string& at) const {
        if (const Json* value = member(object, key)) reference_value(*value, array, at + "." + key);
    }
    void reference_value(const Json& value, const char* array, const std::string& at) const {
        const size_t n = count(array);
        if (!value.is_number_integer() || value.get<int64_t>() < 0 ||
            uint64_t(value.get<int64_t>()) >= n)
            fail(at, "'" + shown(value) + "' is not an index into " + array + " (the file has " +
                         std::to_string(n) + ")");
    }

    const Json& doc_;
    const std::string& source_;
    bool binary_;
    long long bin_chunk_;
    const std::string& base_dir_;
};

}  // namespace

void check_gltf_json(std::string_view text, const std::string& source, bool binary,
                     long long bin_chunk, const std::string& base_dir) {
    const Json doc = parse_json(std::string(text), source);
    GltfJsonCheck(doc, source, binary, bin_chunk, base_dir).run();
}

}  // namespace glint
