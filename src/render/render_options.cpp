#include "render/render_options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <type_traits>

#include <fmt/core.h>

#include "core/error.h"
#include "core/named_values.h"
#include "raster/msaa.h"

namespace glint {

namespace {

template <typename T>
using Field = T& (*)(RenderSettings&);

RenderOption integer(const char* key, const char* flag, const char* help, uint32_t group,
                     Field<int> field, int64_t min, int64_t max) {
    return {key, flag, help, group, [=](RenderSettings& s, const OptionInput& in) {
                field(s) = int(in.integer(min, max));
            }};
}

RenderOption seed(const char* key, const char* flag, const char* help, uint32_t group,
                  Field<uint64_t> field) {
    return {key, flag, help, group, [=](RenderSettings& s, const OptionInput& in) {
                field(s) = uint64_t(in.integer(0, INT64_MAX));
            }};
}

// A float in [min, max], or > 0 when `positive`.
RenderOption number(const char* key, const char* flag, const char* help, uint32_t group,
                    Field<float> field, bool positive, float min = 0.0f, float max = 0.0f) {
    return {key, flag, help, group, [=](RenderSettings& s, const OptionInput& in) {
                float v = in.number();
                if (positive && !(v > 0.0f)) in.fail("must be positive");
                if (!positive && !(v >= min && v <= max))
                    in.fail(fmt::format("must be between {:g} and {:g}", min, max));
                field(s) = v;
            }};
}

RenderOption boolean(const char* key, const char* flag, const char* help, uint32_t group,
                     Field<bool> field, bool switch_value) {
    RenderOption option{key, flag, help, group,
                        [=](RenderSettings& s, const OptionInput& in) { field(s) = in.boolean(); }};
    option.is_switch = true;
    option.switch_value = switch_value;
    return option;
}

template <typename E, size_t N>
RenderOption choice(const char* key, const char* flag, const char* help, uint32_t group,
                    std::type_identity_t<Field<E>> field, const NamedValue<E> (&names)[N],
                    const char* what) {
    return {key, flag, std::string(help) + ": " + names_of(names), group,
            [=, &names](RenderSettings& s, const OptionInput& in) {
                const std::string name = in.text();
                const E* value = find_named(names, name);
                if (!value) in.fail(unknown_name_message(names, name, what));
                field(s) = *value;
            }};
}

std::vector<std::string> comma_separated(const std::string& text) {
    std::vector<std::string> words;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(',', start);
        words.push_back(text.substr(start, comma - start));
        if (comma == std::string::npos) return words;
        start = comma + 1;
    }
}

PixelRect parse_crop(const OptionInput& in) {
    const std::string text = in.text();
    const std::vector<std::string> words = comma_separated(text);
    int v[4] = {};
    bool ok = words.size() == 4;
    for (size_t i = 0; ok && i < 4; ++i) {
        const char* end = words[i].data() + words[i].size();
        auto [ptr, ec] = std::from_chars(words[i].data(), end, v[i]);
        ok = ec == std::errc() && ptr == end && !words[i].empty();
    }
    if (!ok) in.fail("expected four integers x0,y0,x1,y1 (pixels), got '" + text + "'");
    return {v[0], v[1], v[2], v[3]};
}

uint32_t parse_aovs(const OptionInput& in) {
    uint32_t aovs = 0;
    for (const std::string& name : comma_separated(in.text())) {
        const Aov* aov = find_named(kAovNames, name);
        if (!aov) in.fail(unknown_name_message(kAovNames, name, "AOV"));
        aovs |= aov_bit(*aov);
    }
    return aovs;
}

const std::vector<RenderOption>& table() {
    static const std::vector<RenderOption> options = [] {
        std::vector<RenderOption> o;
        o.push_back({"integrator", "--integrator", "Integrator:" + method_help(), 0,
                     [](RenderSettings& s, const OptionInput& in) {
                         const std::string name = in.text();
                         for (const MethodInfo& m : methods())
                             if (name == m.name) return void(s.method = m.method);
                         in.fail("unknown integrator '" + name + "' (available: " + method_names() +
                                 ")");
                     }});
        o.push_back(integer(
            "width", "--width", "Image width in pixels", kImageOptions,
            [](RenderSettings& s) -> int& { return s.width; }, 1, 1 << 16));
        o.push_back(integer(
            "height", "--height", "Image height in pixels", kImageOptions,
            [](RenderSettings& s) -> int& { return s.height; }, 1, 1 << 16));
        o.push_back(number(
            "exposure", "--exposure", "Exposure in stops, PNG only", kImageOptions,
            [](RenderSettings& s) -> float& { return s.exposure; }, false, -64.0f, 64.0f));
        o.push_back(choice(
            "tonemap", "--tonemap", "PNG tone map", kImageOptions,
            [](RenderSettings& s) -> ToneMap& { return s.tone_map; }, kToneMapNames, "tone map"));
        o.push_back({"crop", "--crop",
                     "Render and write only pixels [x0, x1) x [y0, y1): x0,y0,x1,y1 (bit-identical "
                     "to that region of the whole image)",
                     kImageOptions,
                     [](RenderSettings& s, const OptionInput& in) { s.crop = parse_crop(in); }});
        o.push_back(
            {"aov", "--aov",
             "Layers written with the image (EXR only), comma-separated: " + names_of(kAovNames),
             kAovOption,
             [](RenderSettings& s, const OptionInput& in) { s.aovs = parse_aovs(in); }});
        o.push_back(integer(
            "spp", "--spp",
            "Samples per pixel: passes of one camera sample (ray methods), mutations (mlt), "
            "supersamples averaged in linear light (raster)",
            kSampleOptions, [](RenderSettings& s) -> int& { return s.samples_per_pixel; }, 1,
            1 << 20));
        o.push_back(seed("seed", "--seed", "Random seed", kSeedOption,
                         [](RenderSettings& s) -> uint64_t& { return s.seed; }));
        o.push_back(integer(
            "max_depth", "--max-depth",
            "Maximum depth: Whitted recursion; scattering events of path and light", kDepthOption,
            [](RenderSettings& s) -> int& { return s.max_depth; }, 0, 1024));
        o.push_back(integer(
            "light_samples", "--light-samples",
            "Shadow rays per point for the area lights together (and for the environment map)",
            kLightSampleOption, [](RenderSettings& s) -> int& { return s.light_samples; }, 1,
            4096));
        o.push_back(boolean(
            "next_event", "--no-nee",
            "Path tracing without next-event estimation (BSDF sampling only)", kNextEventOption,
            [](RenderSettings& s) -> bool& { return s.next_event; }, false));
        o.push_back(choice(
            "filter", "--filter", "Reconstruction filter of the ray methods", kFilterOption,
            [](RenderSettings& s) -> PixelFilter& { return s.filter; }, kPixelFilterNames,
            "filter"));
        o.push_back(choice(
            "sampler", "--sampler", "Camera samples of the ray methods, path's and mlt's numbers",
            kSamplerOption, [](RenderSettings& s) -> SamplerKind& { return s.sampler; },
            kSamplerNames, "sampler"));
        o.push_back(choice(
            "accel", "--accel", "Ray accelerator (glint's own BVH is bvh)", kRayOptions,
            [](RenderSettings& s) -> AcceleratorKind& { return s.accelerator; }, kAcceleratorNames,
            "accelerator"));
        o.push_back(choice(
            "shading", "--shading", "Rasterizer shader", kRasterOptions,
            [](RenderSettings& s) -> RasterShading& { return s.shading; }, kRasterShadingNames,
            "shading"));
        o.push_back(boolean(
            "local_viewer", nullptr,
            "Rasterizer specular towards the eye (true) or along the view axis", kRasterOptions,
            [](RenderSettings& s) -> bool& { return s.local_viewer; }, true));
        o.push_back(choice(
            "fill_rule", "--fill-rule",
            "Rasterizer: which triangle owns a pixel centre on an edge, d3d (top-left) or gl "
            "(left and bottom, as Mesa's llvmpipe)",
            kRasterOptions, [](RenderSettings& s) -> FillRule& { return s.fill_rule; },
            kFillRuleNames, "fill rule"));
        o.push_back(choice(
            "shadows", "--shadows",
            "Rasterizer: the punctual lights' shadows from shadow maps, hard (one texel) or pcf "
            "(filtered); lit shadings only",
            kRasterOptions, [](RenderSettings& s) -> ShadowFilter& { return s.shadows; },
            kShadowFilterNames, "shadow filter"));
        o.push_back(number(
            "ao_radius", "--ao-radius",
            "ao, and raster's ao shading: how far occluders count, in scene units (default: a "
            "tenth of the diagonal of the scene's finite bounds)",
            kAoOption, [](RenderSettings& s) -> float& { return s.ao_radius; }, true));
        o.push_back(integer(
            "shadow_map_size", "--shadow-map-size",
            "Rasterizer: texels on a side of each shadow map, default 2048", kRasterOptions,
            [](RenderSettings& s) -> int& { return s.shadow_map_size; }, 64, 16384));
        o.push_back({"msaa", "--msaa",
                     "Rasterizer: multisample anti-aliasing, samples of coverage and depth per "
                     "pixel (1, 2, 4 or 8), each pixel shaded once per triangle seen in it",
                     kRasterOptions, [](RenderSettings& s, const OptionInput& in) {
                         const int64_t samples = in.integer(1, kMaxMsaaSamples);
                         if (!is_msaa_count(samples)) in.fail("must be 1, 2, 4 or 8");
                         s.msaa = int(samples);
                     }});
        o.push_back(choice(
            "pipeline", "--pipeline",
            "Rasterizer: forward or deferred (a G-buffer lit in one pass, each tile by the "
            "lights whose range reaches it) shading of the phong shading",
            kRasterOptions, [](RenderSettings& s) -> RasterPipeline& { return s.pipeline; },
            kRasterPipelineNames, "pipeline"));
        o.push_back(choice(
            "cull", "--cull", "raster: visibility culling (cumulative levels)", kCullOptions,
            [](RenderSettings& s) -> CullLevel& { return s.cull; }, kCullLevelNames, "culling"));
        o.push_back(number(
            "mlt/large_step_probability", "--mlt-large-step",
            "mlt: probability of a large step (a whole new path), default 0.3", kMltOptions,
            [](RenderSettings& s) -> float& { return s.mlt.large_step_probability; }, false, 0.0f,
            1.0f));
        o.push_back(number(
            "mlt/sigma", "--mlt-sigma",
            "mlt: deviation of a small step in primary sample space, default 0.01", kMltOptions,
            [](RenderSettings& s) -> float& { return s.mlt.sigma; }, true));
        o.push_back(integer(
            "mlt/bootstrap_samples", "--mlt-bootstrap",
            "mlt: bootstrap paths that estimate the normalisation, default 100000", kMltOptions,
            [](RenderSettings& s) -> int& { return s.mlt.bootstrap_samples; }, 1, 1 << 30));
        o.push_back(integer(
            "mlt/chains", "--mlt-chains", "mlt: Markov chains, default 256", kMltOptions,
            [](RenderSettings& s) -> int& { return s.mlt.chains; }, 1, 1 << 24));
        o.push_back(number(
            "radiosity/patch_size", "--patch-size",
            "radiosity: longest patch edge in scene units (default: extent / 12)",
            kRadiosityOptions, [](RenderSettings& s) -> float& { return s.radiosity.patch_size; },
            true));
        o.push_back(number(
            "radiosity/threshold", "--radiosity-threshold",
            "radiosity: stop when the unshot power is below this share, default "
            "0.001",
            kRadiosityOptions, [](RenderSettings& s) -> float& { return s.radiosity.threshold; },
            true));
        o.push_back(integer(
            "radiosity/max_shots", nullptr, "radiosity: stop after this many shots in any case",
            kRadiosityOptions, [](RenderSettings& s) -> int& { return s.radiosity.max_shots; }, 1,
            1 << 30));
        o.push_back(choice(
            "radiosity/view", "--radiosity-view",
            "radiosity: show the solution by raster (Gouraud) or raycast", kRadiosityOptions,
            [](RenderSettings& s) -> RadiosityView& { return s.radiosity_view; },
            kRadiosityViewNames, "radiosity view"));
        return o;
    }();
    return options;
}

// The scene's own member of the "render" object (the loader reads it: a background is a light).
constexpr const char* kSceneKey = "background";

// "mlt" for "mlt/sigma", "" for a key of the "render" object itself.
std::string group_of(const std::string& key) {
    size_t slash = key.find('/');
    return slash == std::string::npos ? "" : key.substr(0, slash);
}

// Fails on a member of `object` (at `prefix`: "" for the "render" object itself, "mlt/" for
// its "mlt" object) that no option has.
void check_known_keys(const JsonValue& object, const std::string& prefix) {
    if (!object.is_object()) object.fail("expected an object");
    std::vector<std::string> known;
    std::vector<bool> is_group;
    for (const RenderOption& o : table()) {
        if (!o.key || std::string(o.key).compare(0, prefix.size(), prefix) != 0) continue;
        std::string rest = std::string(o.key).substr(prefix.size());
        std::string first = rest.substr(0, rest.find('/'));
        if (std::find(known.begin(), known.end(), first) != known.end()) continue;
        known.push_back(first);
        is_group.push_back(first.size() < rest.size());
    }
    if (prefix.empty()) known.push_back(kSceneKey), is_group.push_back(false);
    for (auto it = object.raw().begin(); it != object.raw().end(); ++it) {
        const JsonValue member = *object.find(it.key().c_str());
        auto found = std::find(known.begin(), known.end(), it.key());
        if (found == known.end()) {
            std::string list;
            for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
            member.fail("unknown member '" + it.key() + "' (expected one of: " + list + ")");
        }
        if (is_group[size_t(found - known.begin())])
            check_known_keys(member, prefix + it.key() + "/");
    }
}

// The member of `root` at `key` ("mlt/sigma"), if present.
std::optional<JsonValue> find_key(const JsonValue& root, const std::string& key) {
    std::string group = group_of(key);
    if (group.empty()) return root.find(key.c_str());
    std::optional<JsonValue> object = root.find(group.c_str());
    if (!object) return std::nullopt;
    return object->find(key.substr(group.size() + 1).c_str());
}

}  // namespace

int64_t OptionInput::integer(int64_t min, int64_t max) const {
    if (json_) return json_->as_integer(min, max);
    int64_t v = 0;
    auto [end, error] = std::from_chars(word_.data(), word_.data() + word_.size(), v);
    if (error != std::errc() || end != word_.data() + word_.size())
        fail("expected an integer, got '" + word_ + "'");
    if (v < min || v > max)
        fail("must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " +
             word_);
    return v;
}

float OptionInput::number() const {
    if (json_) return json_->as_float();
    char* end = nullptr;
    float v = std::strtof(word_.c_str(), &end);
    if (word_.empty() || end != word_.c_str() + word_.size() || !std::isfinite(v))
        fail("expected a finite number, got '" + word_ + "'");
    return v;
}

bool OptionInput::boolean() const {
    if (json_) return json_->as_bool();
    if (word_ == "true") return true;
    if (word_ == "false") return false;
    fail("expected true or false, got '" + word_ + "'");
}

std::string OptionInput::text() const { return json_ ? json_->as_string() : word_; }

void OptionInput::fail(const std::string& what) const {
    if (json_) json_->fail(what);
    throw InputError("", flag_, what);
}

std::span<const RenderOption> render_options() { return table(); }

bool method_reads(const RenderSettings& settings, const RenderOption& option) {
    return option.group == 0 || (method_info(settings.method).options & option.group) != 0;
}

RenderSettings read_render_settings(const RenderSection& section) {
    RenderSettings settings;
    if (section.value.is_null()) return settings;
    JsonValue root(section.value, section.file, "/render");
    check_known_keys(root, "");
    for (const RenderOption& o : table()) {
        if (!o.key) continue;
        if (std::optional<JsonValue> v = find_key(root, o.key)) {
            o.set(settings, OptionInput(*v));
        }
    }
    return settings;
}

void report_unused_render_keys(const RenderSection& section, const RenderSettings& settings,
                               Diagnostics& diagnostics) {
    if (section.value.is_null()) return;
    // A file's settings for its own integrator are no mistake when --integrator picks another.
    const RenderSettings file_settings = read_render_settings(section);
    JsonValue root(section.value, section.file, "/render");
    const char* method = method_info(settings.method).name;
    for (const RenderOption& o : table())
        if (o.key && !method_reads(settings, o) && !method_reads(file_settings, o) &&
            find_key(root, o.key))
            diagnostics.warn(section.file + ":/render/" + o.key + ": not used by integrator '" +
                             method + "'");
}

}  // namespace glint
