#pragma once

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "core/math.h"

namespace glint {

// A JSON value together with where it came from (file and JSON pointer), so every complaint about
// it names its place: "scene.json:/objects/3/radius: must be positive". only_keys() rejects
// members glint does not know, which catches typos instead of silently ignoring them.
class JsonValue {
  public:
    JsonValue(const nlohmann::json& value, std::string file, std::string pointer = "");

    const std::string& file() const { return file_; }
    const std::string& pointer() const { return pointer_; }
    const nlohmann::json& raw() const { return value_; }
    [[noreturn]] void fail(const std::string& what) const;

    bool is_object() const { return value_.is_object(); }
    bool is_array() const { return value_.is_array(); }
    bool is_string() const { return value_.is_string(); }
    bool has(const char* key) const { return value_.is_object() && value_.contains(key); }

    JsonValue at(const char* key) const;  // required member; the value must be an object
    std::optional<JsonValue> find(const char* key) const;
    JsonValue at(size_t index) const;
    size_t size() const;  // of an array; fails for anything else

    float as_float() const;  // finite
    int64_t as_integer(int64_t min, int64_t max) const;
    bool as_bool() const;
    std::string as_string() const;
    Vec3 as_vec3() const;
    Mat4 as_matrix() const;  // 16 numbers, row by row as a reader writes them

    float get_float(const char* key, float fallback) const;
    float get_positive(const char* key, float fallback) const;  // > 0
    Vec3 get_vec3(const char* key, Vec3 fallback) const;
    Color get_color(const char* key, Color fallback) const;  // each channel ≥ 0
    bool get_bool(const char* key, bool fallback) const;
    std::string get_string(const char* key, const std::string& fallback) const;

    // Fails, naming the first key not in `allowed`.
    void only_keys(std::initializer_list<const char*> allowed) const;

  private:
    JsonValue child(const nlohmann::json& value, const std::string& token) const;

    const nlohmann::json& value_;
    std::string file_;
    std::string pointer_;
};

// Parses JSON text; a syntax error names the file, line and column, a member given twice in
// one object names the object (nlohmann would keep the last silently).
nlohmann::json parse_json(const std::string& text, const std::string& file);

// The deepest nesting of arrays and objects glint accepts in JSON (scene files, glTF): far
// beyond what any scene writes, far below what the recursive parsers' stacks hold.
inline constexpr int kMaxJsonNesting = 256;
// Throws InputError at the first bracket nested deeper than kMaxJsonNesting; call it before
// handing text to any JSON parser.
void check_json_nesting(std::string_view text, const std::string& file);

}  // namespace glint
