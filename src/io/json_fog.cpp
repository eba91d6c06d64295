#include "io/json_fog.h"

#include "core/error.h"

namespace glint {

namespace {

template <typename Enum, size_t N>
Enum choice(const JsonValue& v, const std::pair<const char*, Enum> (&names)[N]) {
    std::string name = v.as_string(), list;
    for (const auto& [text, value] : names) {
        if (name == text) return value;
        list += (list.empty() ? "" : ", ") + std::string(text);
    }
    v.fail("unknown value '" + name + "' (" + list + ")");
}

float non_negative(const JsonValue& v, const char* key, float fallback) {
    auto f = v.find(key);
    if (!f) return fallback;
    float x = f->as_float();
    if (x < 0.0f) f->fail("must not be negative");
    return x;
}

HeightFogLayer read_layer(const JsonValue& v, HeightFogLayer layer) {
    layer.density = non_negative(v, "density", layer.density);
    layer.falloff = non_negative(v, "falloff", layer.falloff);
    layer.height = v.get_float("height", layer.height);
    return layer;
}

HeightFog read_height_fog(const JsonValue& v) {
    v.only_keys({"density", "falloff", "height", "start_distance", "max_opacity", "cutoff_distance",
                 "inscattering", "directional_inscattering", "directional_exponent",
                 "directional_start_distance", "second_layer"});
    HeightFog h;
    h.enabled = true;
    h.layers[0] = read_layer(v, h.layers[0]);
    if (auto second = v.find("second_layer")) {
        second->only_keys({"density", "falloff", "height"});
        h.layers[1] = read_layer(*second, HeightFogLayer{});
        h.layer_count = 2;
    }
    h.start_distance = non_negative(v, "start_distance", h.start_distance);
    h.max_opacity = non_negative(v, "max_opacity", h.max_opacity);
    if (h.max_opacity > 1.0f) v.at("max_opacity").fail("must be between 0 and 1");
    h.cutoff_distance = non_negative(v, "cutoff_distance", h.cutoff_distance);
    h.inscattering = v.get_color("inscattering", h.inscattering);
    h.directional_inscattering =
        v.get_color("directional_inscattering", h.directional_inscattering);
    h.directional_exponent = non_negative(v, "directional_exponent", h.directional_exponent);
    h.directional_start_distance =
        non_negative(v, "directional_start_distance", h.directional_start_distance);
    return h;
}

}  // namespace

FogSettings read_fog(const JsonValue& v) {
    v.only_keys({"mode", "distance", "evaluation", "start", "end", "density", "plane", "color",
                 "vertex_tessellation", "vertex_tolerance", "height", "background"});
    FogSettings fog;
    static const std::pair<const char*, FogMode> kModes[] = {{"none", FogMode::kNone},
                                                             {"linear", FogMode::kLinear},
                                                             {"exp", FogMode::kExp},
                                                             {"exp2", FogMode::kExp2}};
    static const std::pair<const char*, FogDistance> kDistances[] = {
        {"depth", FogDistance::kDeviceDepth},
        {"view", FogDistance::kViewDepth},
        {"range", FogDistance::kRange},
        {"plane", FogDistance::kPlane}};
    if (auto m = v.find("mode")) fog.mode = choice(*m, kModes);
    if (auto d = v.find("distance")) fog.distance = choice(*d, kDistances);
    if (auto e = v.find("evaluation"))
        fog.evaluation = parse_named(kFogEvaluationNames, e->as_string(), "fog evaluation",
                                     e->file(), e->pointer());
    fog.start = v.get_float("start", fog.start);
    fog.end = v.get_float("end", fog.end);
    fog.density = non_negative(v, "density", fog.density);
    if (auto p = v.find("plane")) {
        if (p->size() != 4) p->fail("expected [a, b, c, d] for the plane a·x + b·y + c·z + d = 0");
        Vec3 n(p->at(size_t(0)).as_float(), p->at(size_t(1)).as_float(),
               p->at(size_t(2)).as_float());
        float len = glm::length(n);
        if (!(len > 0.0f)) p->fail("the plane's normal must not be zero");
        fog.plane = Vec4(n / len, p->at(size_t(3)).as_float() / len);
    }
    fog.color = v.get_color("color", fog.color);
    if (auto t = v.find("vertex_tessellation")) fog.vertex_tessellation = int(t->as_integer(0, 6));
    fog.vertex_tolerance = non_negative(v, "vertex_tolerance", fog.vertex_tolerance);
    // Below a ten-thousandth of a level the split would run to the length floor everywhere.
    if (fog.vertex_tolerance > 0.0f && fog.vertex_tolerance < 1e-4f)
        v.at("vertex_tolerance").fail("must be 0 (off) or at least 0.0001");
    if (auto h = v.find("height")) fog.height = read_height_fog(*h);
    fog.apply_to_background = v.get_bool("background", fog.apply_to_background);
    return fog;
}

}  // namespace glint
