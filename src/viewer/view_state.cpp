#include "viewer/view_state.h"

#include <algorithm>
#include <iterator>

namespace glint {

namespace {

constexpr ViewMode kModes[] = {
    {"raster phong", Method::kRaster, RasterShading::kPhong},
    {"raster gouraud", Method::kRaster, RasterShading::kGouraud},
    {"raster unlit", Method::kRaster, RasterShading::kUnlit},
    {"raster ambient", Method::kRaster, RasterShading::kAmbient},
    {"raycast", Method::kRaycast},
    {"whitted", Method::kWhitted},
    {"path", Method::kPath},
    {"light", Method::kLight},
    {"normals", Method::kNormals},
    {"depth", Method::kDepth},
};

constexpr KeyBinding kBindings[] = {
    {"W A S D, Q E", "fly (walk mode: walk) forward, left, back, right; down, up"},
    {"left shift", "4x faster while held"},
    {"mouse drag", "look around"},
    {"wheel", "speed"},
    {"1 .. 9, 0",
     "method: raster phong, gouraud, unlit, ambient; raycast, whitted, path, light, "
     "normals, depth"},
    {"tab", "next method"},
    {"f", "fog on / off"},
    {"v", "fog evaluation: vertex, coordinate, pixel (raster)"},
    {"c", "culling: none, frustum, portals, occluders, all (raster)"},
    {"o", "portal and anti-portal overlay (raster)"},
    {"m", "top-down culling map"},
    {"l", "walk mode"},
    {"p", "play the camera path"},
    {"- =", "resolution scale down, up"},
    {"[ ]", "progressive methods: half, double the passes"},
    {"h", "panel"},
    {"f12", "screenshot and the equivalent glint render command"},
    {"escape", "quit"},
};

template <typename E, size_t N>
E next_of(const NamedValue<E> (&table)[N], E value) {
    for (size_t i = 0; i < N; ++i)
        if (table[i].value == value) return table[(i + 1) % N].value;
    return table[0].value;
}

}  // namespace

std::span<const ViewMode> view_modes() { return kModes; }
std::span<const KeyBinding> key_bindings() { return kBindings; }

bool apply_switch_key(const std::string& key, ViewState& s, bool has_path) {
    if (key.size() == 1 && key[0] >= '0' && key[0] <= '9') {
        const size_t index = key[0] == '0' ? 9 : size_t(key[0] - '1');
        if (index >= std::size(kModes)) return false;
        s.mode = index;
        return true;
    }
    constexpr int kScales = int(std::size(kResolutionScales));
    if (key == "tab")
        s.mode = (s.mode + 1) % std::size(kModes);
    else if (key == "f")
        s.fog = !s.fog;
    else if (key == "v")
        s.fog_evaluation = next_of(kFogEvaluationNames, s.fog_evaluation);
    else if (key == "c")
        s.cull = next_of(kCullLevelNames, s.cull);
    else if (key == "o")
        s.overlay = !s.overlay;
    else if (key == "m")
        s.map = !s.map;
    else if (key == "l")
        s.walk = !s.walk;
    else if (key == "p" && has_path)
        s.playing = !s.playing;
    else if (key == "-")
        s.scale_step = std::min(s.scale_step + 1, kScales - 1);
    else if (key == "=")
        s.scale_step = std::max(s.scale_step - 1, 0);
    else if (key == "[")
        s.spp = std::max(s.spp / 2, 1);
    else if (key == "]")
        s.spp = std::min(s.spp * 2, 1 << 16);
    else if (key == "h")
        s.panel = !s.panel;
    else
        return false;
    return true;
}

}  // namespace glint
