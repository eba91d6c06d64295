#include "io/json_value.h"

#include <cmath>
#include <set>
#include <vector>

#include "core/error.h"
#include "core/memory_budget.h"
#include "io/file_reader.h"

namespace glint {

namespace {

const char* type_name(const nlohmann::json& v) { return v.type_name(); }

// RFC 6901 escaping of a key inside a JSON pointer.
std::string escape_token(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

}  // namespace

JsonValue::JsonValue(const nlohmann::json& value, std::string file, std::string pointer)
    : value_(value), file_(std::move(file)), pointer_(std::move(pointer)) {}

void JsonValue::fail(const std::string& what) const {
    throw InputError(file_, pointer_.empty() ? "/" : pointer_, what);
}

JsonValue JsonValue::child(const nlohmann::json& value, const std::string& token) const {
    return JsonValue(value, file_, pointer_ + "/" + token);
}

JsonValue JsonValue::at(const char* key) const {
    if (!value_.is_object()) fail(std::string("expected an object, got ") + type_name(value_));
    auto it = value_.find(key);
    if (it == value_.end()) fail(std::string("missing required member '") + key + "'");
    return child(*it, escape_token(key));
}

std::optional<JsonValue> JsonValue::find(const char* key) const {
    if (!value_.is_object()) fail(std::string("expected an object, got ") + type_name(value_));
    auto it = value_.find(key);
    if (it == value_.end()) return std::nullopt;
    return child(*it, escape_token(key));
}

JsonValue JsonValue::at(size_t index) const {
    if (!value_.is_array() || index >= value_.size()) fail("index out of range");
    return child(value_[index], std::to_string(index));
}

size_t JsonValue::size() const {
    if (!value_.is_array()) fail(std::string("expected an array, got ") + type_name(value_));
    return value_.size();
}

float JsonValue::as_float() const {
    if (!value_.is_number()) fail(std::string("expected a number, got ") + type_name(value_));
    double d = value_.get<double>();
    if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max()))
        fail("number is not finite in single precision");
    return float(d);
}

int64_t JsonValue::as_integer(int64_t min, int64_t max) const {
    bool integral = value_.is_number_integer() ||
                    (value_.is_number_float() && std::isfinite(value_.get<double>()) &&
                     std::floor(value_.get<double>()) == value_.get<double>());
    if (!integral) fail(std::string("expected an integer, got ") + type_name(value_));
    // Compare in double first so that huge values cannot overflow the conversion.
    double d = value_.is_number_unsigned() ? double(value_.get<uint64_t>()) : value_.get<double>();
    if (d < double(min) || d > double(max))
        fail("must be between " + std::to_string(min) + " and " + std::to_string(max));
    return value_.is_number_unsigned() ? int64_t(value_.get<uint64_t>()) : value_.get<int64_t>();
}

bool JsonValue::as_bool() const {
    if (!value_.is_boolean()) fail(std::string("expected true or false, got ") + type_name(value_));
    return value_.get<bool>();
}

std::string JsonValue::as_string() const {
    if (!value_.is_string()) fail(std::string("expected a string, got ") + type_name(value_));
    return value_.get<std::string>();
}

Vec3 JsonValue::as_vec3() const {
    if (!value_.is_array() || value_.size() != 3) fail("expected an array of 3 numbers");
    return Vec3(at(size_t(0)).as_float(), at(size_t(1)).as_float(), at(size_t(2)).as_float());
}

Mat4 JsonValue::as_matrix() const {
    if (!value_.is_array() || value_.size() != 16) fail("expected an array of 16 numbers");
    Mat4 m;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) m[col][row] = at(size_t(row * 4 + col)).as_float();
    return m;
}

float JsonValue::get_float(const char* key, float fallback) const {
    auto v = find(key);
    return v ? v->as_float() : fallback;
}

float JsonValue::get_positive(const char* key, float fallback) const {
    auto v = find(key);
    if (!v) return fallback;
    float f = v->as_float();
    if (!(f > 0.0f)) v->fail("must be positive");
    return f;
}

Vec3 JsonValue::get_vec3(const char* key, Vec3 fallback) const {
    auto v = find(key);
    return v ? v->as_vec3() : fallback;
}

Color JsonValue::get_color(const char* key, Color fallback) const {
    auto v = find(key);
    if (!v) return fallback;
    Color c = v->as_vec3();
    if (c.r < 0.0f || c.g < 0.0f || c.b < 0.0f) v->fail("colour channels must not be negative");
    return c;
}

bool JsonValue::get_bool(const char* key, bool fallback) const {
    auto v = find(key);
    return v ? v->as_bool() : fallback;
}

std::string JsonValue::get_string(const char* key, const std::string& fallback) const {
    auto v = find(key);
    return v ? v->as_string() : fallback;
}

void JsonValue::only_keys(std::initializer_list<const char*> allowed) const {
    if (!value_.is_object()) fail(std::string("expected an object, got ") + type_name(value_));
    for (auto it = value_.begin(); it != value_.end(); ++it) {
        bool known = false;
        for (const char* key : allowed) known = known || it.key() == key;
        if (known) continue;
        std::string list;
        for (const char* key : allowed) list += (list.empty() ? "" : ", ") + std::string(key);
        child(it.value(), escape_token(it.key()))
            .fail("unknown member '" + it.key() + "' (expected one of: " + list + ")");
    }
}

namespace {

// Follows the parser's events to report a member given twice in one object, with the object's
// JSON pointer.
class DuplicateMemberCheck {
  public:
    explicit DuplicateMemberCheck(const std::string& file) : file_(file) {}

    bool operator()(int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using Event = nlohmann::json::parse_event_t;
        switch (event) {
            case Event::object_start:
            case Event::array_start:
                frames_.push_back({event == Event::object_start, {}, {}, 0});
                break;
            case Event::object_end:
            case Event::array_end:
                frames_.pop_back();
                element_done();
                break;
            case Event::key: {
                Frame& frame = frames_.back();
                frame.key = parsed.get<std::string>();
                if (!frame.keys.insert(frame.key).second)
                    throw InputError(file_, pointer(), "member '" + frame.key + "' given twice");
                break;
            }
            case Event::value:
                element_done();
                break;
        }
        return true;
    }

  private:
    struct Frame {
        bool object;
        std::set<std::string> keys;
        std::string key;  // objects: the member being read
        size_t index;     // arrays: the element being read
    };
    void element_done() {
        if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
    }
    // The pointer of the innermost object.
    std::string pointer() const {
        std::string out;
        for (size_t i = 0; i + 1 < frames_.size(); ++i)
            out += "/" + (frames_[i].object ? escape_token(frames_[i].key)
                                            : std::to_string(frames_[i].index));
        return out.empty() ? "/" : out;
    }
    std::string file_;
    std::vector<Frame> frames_;
};

}  // namespace

void check_json_nesting(std::string_view text, const std::string& file) {
    int depth = 0;
    bool in_string = false, escaped = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonNesting)
                throw InputError(
                    file, line_column(std::string(text.substr(0, i + 1)), i),
                    "JSON nested deeper than " + std::to_string(kMaxJsonNesting) + " levels");
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

nlohmann::json parse_json(const std::string& text, const std::string& file) {
    check_json_nesting(text, file);
    // nlohmann's document takes about 5.4 times the text (a generated level of 20,000 rooms:
    // 88 MB of text, 477 MB at the peak); with a margin.
    check_memory_for(8 * text.size(), file, "parsing its JSON");
    try {
        return nlohmann::json::parse(text, DuplicateMemberCheck(file));
    } catch (const nlohmann::json::out_of_range& e) {
        // A number too large for a double ("1e999"); nlohmann gives no position, so find it.
        std::string what = e.what();
        auto quote = what.find('\'');
        std::string token =
            quote == std::string::npos ? "" : what.substr(quote + 1, what.rfind('\'') - quote - 1);
        size_t at = token.empty() ? std::string::npos : text.find(token);
        throw InputError(file, at == std::string::npos ? "" : line_column(text, at),
                         "number " + token + " is not finite in double precision");
    } catch (const nlohmann::json::parse_error& e) {
        std::string what = e.what();
        // nlohmann's message starts with its own "[json.exception.parse_error.101] parse error
        // at line 1, column 2:"; keep only the description after the position.
        auto colon = what.find(": ", what.find("parse error"));
        throw InputError(
            file, line_column(text, e.byte > 0 ? e.byte - 1 : 0),
            "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2)));
    }
}

}  // namespace glint
