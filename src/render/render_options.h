#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include "core/diagnostics.h"
#include "io/json_value.h"
#include "io/render_section.h"
#include "render/method.h"
#include "render/render_settings.h"

namespace glint {

// One value as given: a member of the scene file's "render" object or a command-line word, with
// its place, so that one parser and one check serve both and every complaint names the place
// ("scene.json:/render/spp: ..." or "--spp: ...").
class OptionInput {
  public:
    explicit OptionInput(const JsonValue& json) : json_(json) {}
    OptionInput(std::string word, std::string flag)
        : word_(std::move(word)), flag_(std::move(flag)) {}

    int64_t integer(int64_t min, int64_t max) const;
    float number() const;  // finite
    bool boolean() const;
    std::string text() const;
    [[noreturn]] void fail(const std::string& what) const;

  private:
    std::optional<JsonValue> json_;
    std::string word_, flag_;
};

// One option of RenderSettings: its key in the scene file's "render" object ("mlt/sigma" for a
// member of a nested object), its command-line flag, what it means, which group of methods read
// it, and how a value is parsed, checked and stored. The JSON reader, the command line and
// --help all come from the one table (pbrt-v4's ParameterDictionary, Mitsuba's Properties).
struct RenderOption {
    const char* key;   // nullptr: command line only
    const char* flag;  // nullptr: scene file only
    std::string help;
    uint32_t group;  // OptionGroup, or 0 for the method itself
    std::function<void(RenderSettings&, const OptionInput&)> set;
    // A command-line switch (no value) that stores `switch_value` in the boolean option.
    bool is_switch = false;
    bool switch_value = true;
};

std::span<const RenderOption> render_options();

// The settings a scene file's "render" object asks for, over glint's defaults; an unknown key or
// a bad value throws InputError naming its place.
RenderSettings read_render_settings(const RenderSection& section);

// Keys of `section` that `settings.method` does not read, as "file:/render/key: not used by
// integrator 'name'" warnings, unless the file's own integrator (which the command line may have
// replaced) reads them.
void report_unused_render_keys(const RenderSection& section, const RenderSettings& settings,
                               Diagnostics& diagnostics);

// Whether settings.method reads the option.
bool method_reads(const RenderSettings& settings, const RenderOption& option);

}  // namespace glint
