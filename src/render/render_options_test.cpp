#include "render/render_options.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "core/rng.h"
#include "support/test_support.h"

namespace glint {
namespace {

RenderSection section_of(const std::string& json) {
    return RenderSection{nlohmann::json::parse(json), "r.json"};
}

// A value the option accepts, as JSON text and as a command-line word.
std::pair<std::string, std::string> valid_value(const RenderOption& o) {
    const std::string key = o.key;
    if (key == "integrator") return {"\"mlt\"", "mlt"};
    if (key == "filter") return {"\"gaussian\"", "gaussian"};
    if (key == "sampler") return {"\"independent\"", "independent"};
    if (key == "accel") return {"\"bvh\"", "bvh"};
    if (key == "shading") return {"\"uv\"", "uv"};
    if (key == "cull") return {"\"portals\"", "portals"};
    if (key == "fill_rule") return {"\"gl\"", "gl"};
    if (key == "shadows") return {"\"pcf\"", "pcf"};
    if (key == "shadow_map_size") return {"512", "512"};
    if (key == "msaa") return {"4", "4"};
    if (key == "pipeline") return {"\"deferred\"", "deferred"};
    if (key == "radiosity/view") return {"\"raycast\"", "raycast"};
    if (key == "tonemap") return {"\"aces\"", "aces"};
    if (key == "crop") return {"\"1,2,30,40\"", "1,2,30,40"};
    if (key == "aov") return {"\"albedo,depth,variance\"", "albedo,depth,variance"};
    if (key == "next_event" || key == "local_viewer") return {"false", "false"};
    if (key.find("probability") != std::string::npos) return {"0.25", "0.25"};
    if (key.find("sigma") != std::string::npos || key.find("threshold") != std::string::npos ||
        key.find("patch_size") != std::string::npos)
        return {"0.125", "0.125"};
    return {"7", "7"};
}

std::string json_for(const std::string& key, const std::string& value) {
    size_t slash = key.find('/');
    if (slash == std::string::npos) return "{\"" + key + "\": " + value + "}";
    return "{\"" + key.substr(0, slash) + "\": {\"" + key.substr(slash + 1) + "\": " + value + "}}";
}

// One description per option: the scene file and the command line store the same value.
TEST(RenderOptions, SceneFileAndCommandLineGiveTheSameSettings) {
    int compared = 0;
    for (const RenderOption& o : render_options()) {
        if (!o.key || !o.flag || o.is_switch) continue;
        SCOPED_TRACE(o.key);
        auto [json, word] = valid_value(o);
        RenderSettings from_file = read_render_settings(section_of(json_for(o.key, json)));
        RenderSettings from_flag;
        o.set(from_flag, OptionInput(word, o.flag));
        EXPECT_EQ(0, std::memcmp(&from_file.mlt, &from_flag.mlt, sizeof(MltSettings)));
        EXPECT_EQ(from_file.method, from_flag.method);
        EXPECT_EQ(from_file.samples_per_pixel, from_flag.samples_per_pixel);
        EXPECT_EQ(from_file.width, from_flag.width);
        EXPECT_EQ(from_file.max_depth, from_flag.max_depth);
        EXPECT_EQ(from_file.filter, from_flag.filter);
        EXPECT_EQ(from_file.sampler, from_flag.sampler);
        EXPECT_EQ(from_file.accelerator, from_flag.accelerator);
        EXPECT_EQ(from_file.shading, from_flag.shading);
        EXPECT_EQ(from_file.cull, from_flag.cull);
        EXPECT_EQ(from_file.fill_rule, from_flag.fill_rule);
        EXPECT_EQ(from_file.shadows, from_flag.shadows);
        EXPECT_EQ(from_file.shadow_map_size, from_flag.shadow_map_size);
        EXPECT_EQ(from_file.msaa, from_flag.msaa);
        EXPECT_EQ(from_file.pipeline, from_flag.pipeline);
        EXPECT_EQ(from_file.radiosity_view, from_flag.radiosity_view);
        EXPECT_EQ(from_file.radiosity.patch_size, from_flag.radiosity.patch_size);
        EXPECT_EQ(from_file.exposure, from_flag.exposure);
        EXPECT_EQ(from_file.tone_map, from_flag.tone_map);
        EXPECT_EQ(from_file.crop, from_flag.crop);
        EXPECT_EQ(from_file.aovs, from_flag.aovs);
        ++compared;
    }
    EXPECT_GE(compared, 20);
}

// Random render objects, from known and unknown keys with values of every JSON type: each is
// read or refused with an InputError that names a place under /render, never anything else.
TEST(RenderOptions, RandomRenderObjectsAreReadOrRefusedByPlace) {
    const char* keys[] = {"width", "spp",        "integrator", "mlt",        "radiosity", "filter",
                          "seed",  "next_event", "bogus",      "background", "max_depth", "cull"};
    const char* values[] = {"0",
                            "1",
                            "-3",
                            "1e40",
                            "2.5",
                            "\"path\"",
                            "\"x\"",
                            "true",
                            "null",
                            "[1, 2]",
                            "{\"sigma\": 0}",
                            "{\"chains\": 4, \"view\": \"raycast\"}",
                            "70000"};
    Rng rng(7, 0);
    int read = 0, refused = 0;
    for (int trial = 0; trial < 400; ++trial) {
        std::string json = "{";
        int members = 1 + int(rng.next_u32() % 4);
        for (int m = 0; m < members; ++m) {
            if (m) json += ", ";
            json += "\"" + std::string(keys[rng.next_u32() % std::size(keys)]) +
                    "\": " + values[rng.next_u32() % std::size(values)];
        }
        json += "}";
        SCOPED_TRACE(json);
        try {
            RenderSettings settings = read_render_settings(section_of(json));
            Diagnostics diagnostics;
            report_unused_render_keys(section_of(json), settings, diagnostics);
            ++read;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("r.json:/render", 0), 0u) << e.what();
            ++refused;
        }
    }
    EXPECT_GT(read, 10);
    EXPECT_GT(refused, 100);
}

TEST(RenderOptions, KeysTheMethodDoesNotReadAreWarnedAboutByPlace) {
    RenderSection section =
        section_of(R"({"integrator": "path", "light_samples": 4, "mlt": {"chains": 8}, "spp": 2})");
    RenderSettings settings = read_render_settings(section);
    Diagnostics diagnostics;
    report_unused_render_keys(section, settings, diagnostics);
    ASSERT_EQ(diagnostics.warnings.size(), 2u);
    EXPECT_EQ(diagnostics.warnings[0],
              "r.json:/render/light_samples: not used by integrator 'path'");
    EXPECT_EQ(diagnostics.warnings[1], "r.json:/render/mlt/chains: not used by integrator 'path'");

    // --integrator raster over the file's path: spp was the file's path's, no mistake.
    settings.method = Method::kRaster;
    Diagnostics overridden;
    report_unused_render_keys(section, settings, overridden);
    ASSERT_EQ(overridden.warnings.size(), 2u);
    EXPECT_EQ(overridden.warnings[0],
              "r.json:/render/light_samples: not used by integrator 'raster'");
}

}  // namespace
}  // namespace glint
