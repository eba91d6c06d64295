#include "io/ply_loader.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "io/file_reader.h"

namespace glint {

namespace {

enum class Format { kAscii, kBinaryLittle, kBinaryBig };
enum class Scalar { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct Property {
    std::string name;
    Scalar type = Scalar::kFloat32;
    bool is_list = false;
    Scalar count_type = Scalar::kUint8;
};

struct Element {
    std::string name;
    uint64_t count = 0;
    std::vector<Property> properties;
};

bool parse_scalar(const std::string& word, Scalar& out) {
    static const std::pair<const char*, Scalar> names[] = {
        {"char", Scalar::kInt8},      {"int8", Scalar::kInt8},       {"uchar", Scalar::kUint8},
        {"uint8", Scalar::kUint8},    {"short", Scalar::kInt16},     {"int16", Scalar::kInt16},
        {"ushort", Scalar::kUint16},  {"uint16", Scalar::kUint16},   {"int", Scalar::kInt32},
        {"int32", Scalar::kInt32},    {"uint", Scalar::kUint32},     {"uint32", Scalar::kUint32},
        {"float", Scalar::kFloat32},  {"float32", Scalar::kFloat32}, {"double", Scalar::kFloat64},
        {"float64", Scalar::kFloat64}};
    for (const auto& [name, type] : names)
        if (word == name) {
            out = type;
            return true;
        }
    return false;
}

size_t scalar_size(Scalar s) {
    switch (s) {
        case Scalar::kInt8:
        case Scalar::kUint8:
            return 1;
        case Scalar::kInt16:
        case Scalar::kUint16:
            return 2;
        case Scalar::kInt32:
        case Scalar::kUint32:
        case Scalar::kFloat32:
            return 4;
        case Scalar::kFloat64:
            return 8;
    }
    return 4;
}

// Reads values one at a time from the body, ASCII or binary, failing with the place.
class BodyReader {
  public:
    BodyReader(const std::string& bytes, size_t start, Format format, const std::string& source)
        : bytes_(bytes), pos_(start), format_(format), source_(source) {}

    double read(Scalar type, const std::string& place) {
        if (format_ == Format::kAscii) return read_ascii(type, place);
        const size_t n = scalar_size(type);
        if (pos_ > bytes_.size() || bytes_.size() - pos_ < n)
            throw InputError(source_, place, "file ends early");
        unsigned char b[8];
        std::memcpy(b, bytes_.data() + pos_, n);
        pos_ += n;
        const bool swap =
            (format_ == Format::kBinaryBig) != (std::endian::native == std::endian::big);
        if (swap)
            for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
        switch (type) {
            case Scalar::kInt8:
                return double(int8_t(b[0]));
            case Scalar::kUint8:
                return double(b[0]);
            case Scalar::kInt16: {
                int16_t v;
                std::memcpy(&v, b, 2);
                return v;
            }
            case Scalar::kUint16: {
                uint16_t v;
                std::memcpy(&v, b, 2);
                return v;
            }
            case Scalar::kInt32: {
                int32_t v;
                std::memcpy(&v, b, 4);
                return v;
            }
            case Scalar::kUint32: {
                uint32_t v;
                std::memcpy(&v, b, 4);
                return v;
            }
            case Scalar::kFloat32: {
                float v;
                std::memcpy(&v, b, 4);
                return v;
            }
            case Scalar::kFloat64: {
                double v;
                std::memcpy(&v, b, 8);
                return v;
            }
        }
        return 0.0;
    }

  private:
    double read_ascii(Scalar type, const std::string& place) {
        while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_])))
            ++pos_;
        size_t end = pos_;
        while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end]))) ++end;
        if (end == pos_) throw InputError(source_, place, "file ends early");
        const std::string word = bytes_.substr(pos_, end - pos_);
        pos_ = end;
        char* stop = nullptr;
        const double v = std::strtod(word.c_str(), &stop);
        if (stop != word.c_str() + word.size() || !std::isfinite(v))
            throw InputError(source_, place, "'" + word + "' is not a number");
        if (type != Scalar::kFloat32 && type != Scalar::kFloat64 && v != std::floor(v))
            throw InputError(source_, place, "'" + word + "' is not an integer");
        return v;
    }

    const std::string& bytes_;
    size_t pos_;
    Format format_;
    const std::string& source_;
};

struct Header {
    Format format = Format::kAscii;
    std::vector<Element> elements;
    size_t body = 0;
};

Header parse_header(const std::string& bytes, const std::string& source) {
    Header h;
    size_t pos = 0;
    int line_number = 0;
    bool format_seen = false;
    auto next_line = [&](std::string& line) {
        if (pos >= bytes.size()) return false;
        size_t end = bytes.find('\n', pos);
        if (end == std::string::npos) end = bytes.size();
        line = bytes.substr(pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        pos = end < bytes.size() ? end + 1 : end;  // a last line without '\n' ends the bytes
        ++line_number;
        return true;
    };
    std::string line;
    if (!next_line(line) || line != "ply")
        throw InputError(source, "1", "not a PLY file (no 'ply' line)");
    while (true) {
        if (line_number > 10000 || !next_line(line))
            throw InputError(source, "header", "no 'end_header' line");
        const std::string place = "header line " + std::to_string(line_number);
        std::istringstream in(line);
        std::string word;
        in >> word;
        if (word.empty() || word == "comment" || word == "obj_info") continue;
        if (word == "end_header") break;
        if (word == "format") {
            std::string name, version;
            in >> name >> version;
            if (name == "ascii")
                h.format = Format::kAscii;
            else if (name == "binary_little_endian")
                h.format = Format::kBinaryLittle;
            else if (name == "binary_big_endian")
                h.format = Format::kBinaryBig;
            else
                throw InputError(source, place, "unknown format '" + name + "'");
            format_seen = true;
        } else if (word == "element") {
            Element e;
            long double count = -1;
            in >> e.name >> count;
            if (!in || count < 0 || count > 1e9L)
                throw InputError(source, place, "element needs a name and a count (at most 10^9)");
            e.count = uint64_t(count);
            h.elements.push_back(e);
        } else if (word == "property") {
            if (h.elements.empty()) throw InputError(source, place, "property before any element");
            Property p;
            std::string type;
            in >> type;
            if (type == "list") {
                std::string count_type, item_type;
                in >> count_type >> item_type >> p.name;
                p.is_list = true;
                if (!parse_scalar(count_type, p.count_type) || !parse_scalar(item_type, p.type) ||
                    p.count_type == Scalar::kFloat32 || p.count_type == Scalar::kFloat64)
                    throw InputError(source, place, "bad list property types");
            } else {
                in >> p.name;
                if (!parse_scalar(type, p.type))
                    throw InputError(source, place, "unknown property type '" + type + "'");
            }
            if (p.name.empty()) throw InputError(source, place, "property without a name");
            h.elements.back().properties.push_back(p);
        } else {
            throw InputError(source, place, "unknown header keyword '" + word + "'");
        }
    }
    if (!format_seen) throw InputError(source, "header", "no 'format' line");
    h.body = pos;
    return h;
}

int find_property(const Element& e, std::initializer_list<const char*> names) {
    for (const char* name : names)
        for (size_t i = 0; i < e.properties.size(); ++i)
            if (e.properties[i].name == name && !e.properties[i].is_list) return int(i);
    return -1;
}

}  // namespace

TriangleMesh read_ply_from_memory(const std::string& bytes, const std::string& source,
                                  Diagnostics& diagnostics) {
    const Header header = parse_header(bytes, source);
    BodyReader body(bytes, header.body, header.format, source);
    TriangleMesh mesh;
    mesh.name = std::filesystem::path(source).stem().string();
    std::set<std::string> warned;
    auto warn_once = [&](const std::string& what) {
        if (warned.insert(what).second) diagnostics.warn(source + ": " + what);
    };
    bool vertices_read = false;
    for (const Element& e : header.elements) {
        const std::string element_place = "element " + e.name;
        if (e.name == "vertex") {
            const int x = find_property(e, {"x"}), y = find_property(e, {"y"}),
                      z = find_property(e, {"z"});
            if (x < 0 || y < 0 || z < 0)
                throw InputError(source, element_place, "vertices need x, y and z");
            const int nx = find_property(e, {"nx"}), ny = find_property(e, {"ny"}),
                      nz = find_property(e, {"nz"});
            const int u = find_property(e, {"u", "s", "texture_u", "texture_s"}),
                      v = find_property(e, {"v", "t", "texture_v", "texture_t"});
            const int r = find_property(e, {"red", "r"}), g = find_property(e, {"green", "g"}),
                      b = find_property(e, {"blue", "b"}), a = find_property(e, {"alpha", "a"});
            const bool normals = nx >= 0 && ny >= 0 && nz >= 0, uvs = u >= 0 && v >= 0,
                       colors = r >= 0 && g >= 0 && b >= 0;
            std::vector<bool> used(e.properties.size(), false);
            for (int i : {x, y, z}) used[size_t(i)] = true;
            if (normals)
                for (int i : {nx, ny, nz}) used[size_t(i)] = true;
            if (uvs)
                for (int i : {u, v}) used[size_t(i)] = true;
            if (colors)
                for (int i : {r, g, b, a})
                    if (i >= 0) used[size_t(i)] = true;
            for (size_t i = 0; i < e.properties.size(); ++i)
                if (!used[i])
                    warn_once("vertex property '" + e.properties[i].name + "' is not used");
            if (e.count > bytes.size())
                throw InputError(source, element_place, "more vertices than the file has bytes");
            std::vector<double> values(e.properties.size());
            for (uint64_t k = 0; k < e.count; ++k) {
                const std::string place = "vertex " + std::to_string(k);
                for (size_t i = 0; i < e.properties.size(); ++i) {
                    if (e.properties[i].is_list) {
                        const double n = body.read(e.properties[i].count_type, place);
                        if (n < 0 || n > 1e6) throw InputError(source, place, "bad list length");
                        for (int j = 0; j < int(n); ++j) body.read(e.properties[i].type, place);
                        continue;
                    }
                    values[i] = body.read(e.properties[i].type, place);
                    if (!std::isfinite(values[i]) || std::fabs(values[i]) > 1e30)
                        throw InputError(source, place,
                                         "'" + e.properties[i].name + "' is not a finite number");
                }
                mesh.positions.emplace_back(values[size_t(x)], values[size_t(y)],
                                            values[size_t(z)]);
                if (normals)
                    mesh.normals.emplace_back(values[size_t(nx)], values[size_t(ny)],
                                              values[size_t(nz)]);
                if (uvs) mesh.uvs.emplace_back(values[size_t(u)], 1.0 - values[size_t(v)]);
                if (colors) {
                    // 8-bit channels are 0–255; float ones 0–1. Both are taken as linear.
                    auto channel = [&](int i) {
                        const Scalar t = e.properties[size_t(i)].type;
                        const double value = values[size_t(i)];
                        return float(
                            t == Scalar::kFloat32 || t == Scalar::kFloat64 ? value : value / 255.0);
                    };
                    mesh.colors.emplace_back(channel(r), channel(g), channel(b),
                                             a >= 0 ? channel(a) : 1.0f);
                }
            }
            vertices_read = true;
        } else if (e.name == "face") {
            int list = -1;
            for (size_t i = 0; i < e.properties.size(); ++i)
                if (e.properties[i].is_list && (e.properties[i].name == "vertex_indices" ||
                                                e.properties[i].name == "vertex_index"))
                    list = int(i);
            if (list < 0)
                throw InputError(source, element_place, "faces need a vertex_indices list");
            if (!vertices_read)
                throw InputError(source, element_place, "faces come before the vertices");
            if (e.count > bytes.size())
                throw InputError(source, element_place, "more faces than the file has bytes");
            for (size_t i = 0; i < e.properties.size(); ++i)
                if (int(i) != list)
                    warn_once("face property '" + e.properties[i].name + "' is not used");
            std::vector<uint32_t> corners;
            for (uint64_t k = 0; k < e.count; ++k) {
                const std::string place = "face " + std::to_string(k);
                for (size_t i = 0; i < e.properties.size(); ++i) {
                    const Property& p = e.properties[i];
                    if (!p.is_list) {
                        body.read(p.type, place);
                        continue;
                    }
                    const double n = body.read(p.count_type, place);
                    if (n < 0 || n > 1e6) throw InputError(source, place, "bad list length");
                    corners.clear();
                    for (int j = 0; j < int(n); ++j) {
                        const double index = body.read(p.type, place);
                        if (int(i) != list) continue;
                        if (index < 0 || index >= double(mesh.positions.size()))
                            throw InputError(source, place,
                                             "vertex index " + std::to_string(int64_t(index)) +
                                                 " is out of range (" +
                                                 std::to_string(mesh.positions.size()) +
                                                 " vertices)");
                        corners.push_back(uint32_t(index));
                    }
                    if (int(i) != list) continue;
                    if (corners.size() < 3) {
                        warn_once("faces with fewer than three corners are skipped");
                        continue;
                    }
                    for (size_t c = 1; c + 1 < corners.size(); ++c)
                        mesh.indices.insert(mesh.indices.end(),
                                            {corners[0], corners[c], corners[c + 1]});
                }
            }
        } else {
            warn_once("element '" + e.name + "' is not used");
            for (uint64_t k = 0; k < e.count; ++k)
                for (const Property& p : e.properties) {
                    const std::string place = e.name + " " + std::to_string(k);
                    if (!p.is_list) {
                        body.read(p.type, place);
                        continue;
                    }
                    const double n = body.read(p.count_type, place);
                    if (n < 0 || n > 1e6) throw InputError(source, place, "bad list length");
                    for (int j = 0; j < int(n); ++j) body.read(p.type, place);
                }
        }
    }
    if (mesh.positions.empty()) throw InputError(source, "", "no vertices");
    return mesh;
}

TriangleMesh read_ply(const std::string& path, Diagnostics& diagnostics) {
    return read_ply_from_memory(read_file(path), path, diagnostics);
}

void load_ply(const std::string& path, const ImportOptions& options, Scene& scene,
              Diagnostics& diagnostics) {
    TriangleMesh mesh = read_ply(path, diagnostics);
    Instance inst;
    inst.name = mesh.name;
    inst.kind = ShapeKind::kMesh;
    inst.shape = uint32_t(scene.meshes.size());
    inst.world_from_object = options.world_from_file;
    inst.material = options.material_override >= 0 ? options.material_override : 0;
    scene.meshes.push_back(std::move(mesh));
    scene.instances.push_back(inst);
}

}  // namespace glint
